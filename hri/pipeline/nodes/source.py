"""Source node: frames from a recording (optionally looped) or camera devices, as `SourceItem`s.

A recording is decoded once, shrunk by ``image_scale`` (the calibration is rescaled to match) and,
when looped, replayed from memory: ``restart`` jumps back to frame 0, ``bounce`` plays backwards
so the person's motion stays continuous. Play time ``stamp_s`` keeps increasing across loops
(one frame period per recorded position), so downstream stages see one monotonic clock.
Frames the reader skips (corrupt, wrong size) leave a gap in ``tick`` and are counted.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from hri.core.errors import ConfigError, InputDataError
from hri.pipeline.config import LoopMode
from perception.calibration import Rig
from perception.recording import Recording, RigFrame, open_recording


@dataclass(frozen=True)
class SourceItem:
    """One delivered frame: the rig images, its place in the play sequence and play direction.

    frame.stamp_s: play time [s]; frame.frame_index: index in the recording (or capture count);
    tick: position in the play sequence; direction: +1 forwards, −1 backwards (bounce).
    """

    frame: RigFrame
    tick: int
    direction: int = 1


@dataclass
class SourceReport:
    """What the source noticed: skipped frames (by cause), stalled views, loops played."""

    skipped: int = 0
    stalled_views: list[str] = field(default_factory=list)
    loops: int = 0
    notes: list[str] = field(default_factory=list)


def _scaled(image: NDArray[np.uint8], scale: float) -> NDArray[np.uint8]:
    if scale == 1.0:
        return image
    h, w = image.shape[:2]
    out = cv2.resize(image, (max(1, round(w * scale)), max(1, round(h * scale))),
                     interpolation=cv2.INTER_AREA)
    return np.asarray(out, dtype=np.uint8)


def scaled_rig(rig: Rig, sizes: dict[str, tuple[int, int]], scale: float,
               full_size: Sequence[str] = ()) -> Rig:
    """Return the rig's cameras for images shrunk by ``scale`` (each K rescaled to the new size).

    full_size: views delivered unshrunk (a stereo pair the depth stage shrinks itself).
    """
    cams = []
    for cam in rig:
        w, h = sizes[cam.name]
        f = 1.0 if cam.name in full_size else scale
        cams.append(cam.with_image_size(max(1, round(w * f)), max(1, round(h * f))))
    return Rig(tuple(cams), rig.source)


class RecordingSource:
    """Frames of a recording, looped as configured, at most ``max_ticks`` of them.

    path: recording folder; views: the views to deliver (default all); image_scale: (0, 1];
    full_size_views: views delivered at their recorded size (a rectified stereo pair).
    """

    def __init__(self, path: str | Path, *, views: Sequence[str] = (), loop: LoopMode = "none",
                 image_scale: float = 1.0, max_ticks: int | None = None,
                 full_size_views: Sequence[str] = ()) -> None:
        if not 0.0 < image_scale <= 1.0:
            raise ConfigError(f"image_scale is {image_scale}; accepted: (0, 1]")
        self.recording: Recording = open_recording(path, views=list(views) or None)
        self.views = self.recording.views
        self.loop = loop
        self.image_scale = image_scale
        self.max_ticks = max_ticks
        self.fps = self.recording.info.fps
        self.full_size_views = tuple(full_size_views)
        self.rig = scaled_rig(self.recording.rig.select(self.views), self.recording.sizes,
                              image_scale, self.full_size_views)
        self.report = SourceReport()
        self._cache: list[tuple[int, dict[str, NDArray[np.uint8]]]] = []

    @property
    def frame_count(self) -> int:
        """Frames in one pass of the recording."""
        return self.recording.info.frame_count

    def _first_pass(self) -> Iterator[tuple[int, dict[str, NDArray[np.uint8]]]]:
        expected = 0
        for rf in self.recording.frames():
            if rf.frame_index != expected:
                gap = rf.frame_index - expected
                self.report.skipped += gap
                self.report.notes.append(f"frames {expected}..{rf.frame_index - 1} skipped by "
                                         "the reader (corrupt or wrong size)")
            expected = rf.frame_index + 1
            views = {k: _scaled(np.asarray(v), 1.0 if k in self.full_size_views
                                else self.image_scale) for k, v in rf.views.items()}
            if self.loop != "none":
                self._cache.append((rf.frame_index, views))
            yield rf.frame_index, views
        c = self.recording.counters
        if c.truncated_at is not None:
            self.report.notes.extend(c.notes)
        if not self._cache and self.loop != "none":
            return

    def _positions(self) -> Iterator[tuple[int, int, dict[str, NDArray[np.uint8]]]]:
        """Yield (recorded position, direction, views) in play order."""
        for index, views in self._first_pass():
            yield index, 1, views
        if self.loop == "none" or len(self._cache) < 2:
            return
        forward = True
        while True:
            self.report.loops += 1
            if self.loop == "restart":
                seq = self._cache
                direction = 1
            else:
                forward = not forward
                seq = self._cache[::-1][1:] if not forward else self._cache[1:]
                direction = 1 if forward else -1
            for index, views in seq:
                yield index, direction, views

    def __iter__(self) -> Iterator[SourceItem]:
        tick = -1
        first_pass = True
        for index, direction, views in self._positions():
            if first_pass and direction == 1 and index > tick:
                tick = index  # the first pass keeps the recorded gaps of skipped frames
            else:
                first_pass = False
                tick += 1
            if self.max_ticks is not None and tick >= self.max_ticks:
                return
            stamp = self.recording.info.start_s + tick / self.fps
            yield SourceItem(RigFrame(views=views, stamp_s=stamp, frame_index=index), tick,
                             direction)


class CameraSource:
    """Live frames from OpenCV capture devices (one per view), stamped on an injected clock.

    A view that delivers nothing for ``stall_s`` is reported in ``report.stalled_views`` and the
    source yields nothing until it returns (downstream then sees stale perception and brakes);
    after ``give_up_s`` without a complete frame the iteration ends (the daemon restarts it).
    """

    def __init__(self, devices: Sequence[str], views: Sequence[str], rig: Rig, *,
                 stall_s: float = 0.5, clock: Callable[[], float] = time.monotonic,
                 max_ticks: int | None = None, give_up_s: float = math.inf) -> None:
        if len(devices) != len(views):
            raise ConfigError(f"{len(devices)} devices for {len(views)} views; give one each")
        self.views = tuple(views)
        self.rig = rig.select(self.views)
        self.stall_s = stall_s
        self.max_ticks = max_ticks
        self.report = SourceReport()
        self.give_up_s = give_up_s
        self._clock = clock
        self._caps: list[cv2.VideoCapture] = []
        for dev in devices:
            cap = cv2.VideoCapture(int(dev) if dev.isdigit() else dev)
            if not cap.isOpened():
                for c in self._caps:
                    c.release()
                raise InputDataError(f"camera device {dev!r} could not be opened; accepted: an "
                                     "OpenCV index (\"0\") or a stream URL/path")
            self._caps.append(cap)

    def __iter__(self) -> Iterator[SourceItem]:
        tick = 0
        last_ok = dict.fromkeys(self.views, self._clock())
        try:
            while self.max_ticks is None or tick < self.max_ticks:
                views: dict[str, NDArray[np.uint8]] = {}
                for name, cap in zip(self.views, self._caps, strict=True):
                    ok, img = cap.read()
                    now = self._clock()
                    if ok and img is not None and img.ndim == 3:
                        views[name] = np.asarray(img, dtype=np.uint8)
                        last_ok[name] = now
                    elif now - last_ok[name] > self.stall_s and name not in \
                            self.report.stalled_views:
                        self.report.stalled_views.append(name)
                        self.report.notes.append(f"camera view {name!r} delivered nothing for "
                                                 f"{now - last_ok[name]:.2f} s")
                if len(views) != len(self.views):
                    self.report.skipped += 1
                    if self._clock() - max(last_ok.values()) > self.give_up_s:
                        self.report.notes.append(f"no complete frame for {self.give_up_s} s; "
                                                 "the source stops")
                        return
                    continue
                self.report.stalled_views.clear()
                yield SourceItem(RigFrame(views=views, stamp_s=self._clock(), frame_index=tick),
                                 tick)
                tick += 1
        finally:
            for c in self._caps:
                c.release()


def with_stamp(item: SourceItem, stamp_s: float) -> SourceItem:
    """Return the same item re-stamped (a source whose clock jumped, in tests and tools)."""
    return replace(item, frame=replace(item.frame, stamp_s=stamp_s))
