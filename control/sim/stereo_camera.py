"""A virtual rectified stereo camera in the simulated cell: textured images rendered by MuJoCo.

The depth stage's test bench: two pinhole cameras of one orientation, the right one
``baseline`` along the left one's x axis, looking into a cell whose floor, walls, table, arm
links and people capsules carry random-dot textures (stereo matching needs texture). Images
are what the real SGBM stage (`perception.depth`) then sees; MuJoCo's depth buffer is not
used. Headless rendering needs ``MUJOCO_GL=egl`` (Mesa's software EGL works without a GPU).

Camera conventions: the calibration is the project's (`perception.calibration`: optical frame
x right, y down, z forward, ``p_camera = R p_world + t``); MuJoCo's camera looks along its −z
with y up, so its xyaxes are (x, −y) of the optical frame. Pixel centres are integers, so the
principal point of a W × H image is ((W − 1)/2, (H − 1)/2) and fy = (H/2) / tan(fovy/2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from types import TracebackType

import numpy as np
from numpy.typing import NDArray

from control.arm.robot import FloatArray, Robot
from control.sim.mjcf import SceneExtras
from control.sim.simulation import Simulation
from hri.core.errors import ConfigError
from perception.calibration import CameraModel, Rig

ImageArray = NDArray[np.uint8]


@dataclass(frozen=True)
class StereoCameraSpec:
    """Where the pair looks from: left centre and target [m, world], baseline [m], image, fovy.

    up: the world direction that appears up in the images.
    """

    position: tuple[float, float, float] = (-0.9, 0.0, 2.3)
    target: tuple[float, float, float] = (1.6, 0.0, 0.8)
    baseline: float = 0.2
    width: int = 320
    height: int = 240
    fovy_deg: float = 70.0
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)
    names: tuple[str, str] = ("stereo_left", "stereo_right")

    def __post_init__(self) -> None:
        if not self.baseline > 0.0:
            raise ConfigError(f"stereo baseline is {self.baseline} m; accepted: > 0")
        if not 0.0 < self.fovy_deg < 170.0:
            raise ConfigError(f"stereo fovy is {self.fovy_deg} deg; accepted: (0, 170)")
        if self.width < 16 or self.height < 16:
            raise ConfigError(f"stereo image {self.width}x{self.height}; accepted: >= 16x16")
        z = np.subtract(self.target, self.position)
        if np.linalg.norm(np.cross(z, self.up)) < 1e-6 * max(float(np.linalg.norm(z)), 1e-12):
            raise ConfigError("the stereo camera looks along its up direction; accepted: a "
                              "target not straight above or below the camera")

    @property
    def R_camera_world(self) -> FloatArray:
        """Rotation world → optical frame (3, 3): rows are the optical x, y, z in the world."""
        z = np.subtract(self.target, self.position).astype(np.float64)
        z /= np.linalg.norm(z)
        x = np.cross(z, np.asarray(self.up, dtype=np.float64))
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        return np.stack([x, y, z])

    @property
    def K(self) -> FloatArray:
        """Intrinsics (3, 3) [px] of both cameras."""
        f = 0.5 * self.height / math.tan(math.radians(self.fovy_deg) / 2.0)
        return np.array([[f, 0.0, (self.width - 1) / 2.0], [0.0, f, (self.height - 1) / 2.0],
                         [0.0, 0.0, 1.0]])

    def centres(self) -> tuple[FloatArray, FloatArray]:
        """Optical centres [m, world] of the left and right camera."""
        left = np.asarray(self.position, dtype=np.float64)
        return left, left + self.baseline * self.R_camera_world[0]

    def rig(self) -> Rig:
        """Return the pair's calibration: a rectified two-camera rig (left first)."""
        R = self.R_camera_world
        cams = tuple(CameraModel(name, self.K, np.zeros(0), R, -R @ c, (self.width, self.height))
                     for name, c in zip(self.names, self.centres(), strict=True))
        return Rig(cams, "virtual stereo camera")

    def mjcf_cameras(self) -> tuple[str, ...]:
        """Return the two ``<camera>`` elements for the world body."""
        R = self.R_camera_world
        xy = " ".join(repr(float(v)) for v in (*R[0], *(-R[1])))
        return tuple(
            f'<camera name="{name}" pos="{" ".join(repr(float(v)) for v in c)}" '
            f'xyaxes="{xy}" fovy="{self.fovy_deg!r}"/>'
            for name, c in zip(self.names, self.centres(), strict=True))


@dataclass(frozen=True)
class CellDecor:
    """Static textured geometry of the rendered cell (boxes: centre (3,), half sizes (3,) [m]).

    Defaults: the safety suite's cell (`hri.evaluation.scenarios.people`): a table under the arm's
    base (x ∈ [0, 0.9], y ∈ [−0.7, 0.7], top at 0.75 m) and walls 4.5 m around.
    """

    boxes: tuple[tuple[tuple[float, float, float], tuple[float, float, float]], ...] = (
        ((0.45, 0.0, 0.375), (0.45, 0.7, 0.375)),
        ((4.6, 0.0, 1.5), (0.05, 4.6, 1.5)),
        ((0.0, 4.6, 1.5), (4.6, 0.05, 1.5)),
        ((0.0, -4.6, 1.5), (4.6, 0.05, 1.5)),
        ((-2.6, 0.0, 1.5), (0.05, 4.6, 1.5)),
    )


def cell_extras(spec: StereoCameraSpec, decor: CellDecor = CellDecor()) -> SceneExtras:
    """Textures, materials, offscreen size, the cameras and the cell's boxes as MJCF extras."""
    w, h = spec.width, spec.height
    # Random texels, one texture over each surface (a repeated tile would make matching
    # ambiguous): ~2 cm dots on floor and walls, ~1 cm on the bodies.
    textures = (
        '<texture name="dots" type="2d" builtin="flat" rgb1="0.2 0.2 0.2" width="512" '
        'height="512" mark="random" random="0.5" markrgb="0.85 0.85 0.85"/>',
        '<texture name="dots_cube" type="cube" builtin="flat" rgb1="0.25 0.25 0.35" '
        'width="64" height="64" mark="random" random="0.5" markrgb="0.9 0.85 0.7"/>',
        '<material name="ground" texture="dots"/>',
        '<material name="wall" texture="dots"/>',
        '<material name="body" texture="dots_cube"/>',
    )
    top = (
        f'<visual><global offwidth="{max(w, 640)}" offheight="{max(h, 480)}"/>'
        '<quality shadowsize="0"/><headlight ambient="0.5 0.5 0.5" diffuse="0.4 0.4 0.4"/>'
        '</visual>',
        "<asset>" + "".join(textures) + "</asset>",
    )
    boxes = tuple(
        f'<geom name="decor{i}" type="box" pos="{c[0]!r} {c[1]!r} {c[2]!r}" '
        f'size="{s[0]!r} {s[1]!r} {s[2]!r}" material="wall" contype="0" conaffinity="0"/>'
        for i, (c, s) in enumerate(decor.boxes))
    return SceneExtras(worldbody=(*spec.mjcf_cameras(), *boxes), top_level=top,
                       materials=(("floor", "ground"), ("link", "body"), ("person", "body")))


@dataclass
class StereoRenderer:
    """Renders the pair for an arm state and the people's capsules (owns its own Simulation).

    robot: the arm (placed by its T_world_base); people_capsules: capsules the scene holds.
    """

    robot: Robot
    spec: StereoCameraSpec = field(default_factory=StereoCameraSpec)
    people_capsules: int = 40
    decor: CellDecor = field(default_factory=CellDecor)

    def __post_init__(self) -> None:
        self._sim = Simulation(self.robot, people_capsules=self.people_capsules,
                               timestep=1e-3, control_period=1e-3, floor=True,
                               extras=cell_extras(self.spec, self.decor),
                               arm_motion="prescribed")

    def __enter__(self) -> StereoRenderer:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    def close(self) -> None:
        """Release MuJoCo (the renderer is unusable afterwards)."""
        self._sim.close()

    def render(self, q: FloatArray, segments: FloatArray, radii: FloatArray
               ) -> tuple[ImageArray, ImageArray]:
        """Left and right BGR images (H, W, 3) with the arm at q and the people's capsules.

        segments: (k, 2, 3) capsule axes [m, world]; radii: (k,) [m].
        """
        self._sim.reset(np.asarray(q, dtype=np.float64))
        self._sim.set_person_capsules(np.asarray(segments, dtype=np.float64).reshape(-1, 2, 3),
                                      np.asarray(radii, dtype=np.float64).reshape(-1))
        left, right = (self._sim.render(name, self.spec.width, self.spec.height)[:, :, ::-1]
                       for name in self.spec.names)
        return np.ascontiguousarray(left), np.ascontiguousarray(right)
