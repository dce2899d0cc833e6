"""The architecture's import rule: every module imports only its own layer or the ones below.

Layers, lowest first: the ground (`hri.core`); the domain packages (`perception`, `control`);
the runtime (`hri.transport`, `hri.pipeline`, `hri.viz`, `hri.ros2`); evaluation
(`hri.evaluation`); the command line (`hri.cli`). Imports are read from the source (including
those inside functions), so a lazy import cannot hide an upward dependency.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LAYERS: tuple[tuple[str, ...], ...] = (
    ("hri.core",),
    ("perception", "control"),
    ("hri.transport", "hri.pipeline", "hri.viz", "hri.ros2"),
    ("hri.evaluation",),
    ("hri.cli", "hri.__main__"),
)
PACKAGES = ("hri", "perception", "control")


def _layer(module: str) -> int | None:
    for level, prefixes in enumerate(LAYERS):
        if any(module == p or module.startswith(p + ".") for p in prefixes):
            return level
    return None


def _modules() -> list[tuple[str, Path]]:
    out = []
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            parts = path.relative_to(ROOT).with_suffix("").parts
            name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            out.append((name, path))
    return out


def _imports(path: Path, module: str) -> list[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    names: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.extend(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            names.append(base)
    return [n for n in names if n.split(".")[0] in PACKAGES]


def test_every_project_module_has_a_layer() -> None:
    unplaced = [m for m, _ in _modules() if m not in ("hri",) and _layer(m) is None]
    assert not unplaced, f"modules outside every layer: {unplaced}"


@pytest.mark.parametrize("module,path", _modules(), ids=lambda x: str(x))
def test_imports_point_down(module: str, path: Path) -> None:
    own = _layer(module)
    if own is None:
        return
    upward = []
    for name in _imports(path, module):
        if name == "hri":
            continue
        target = _layer(name)
        if target is None or target > own:
            upward.append(name)
    assert not upward, f"{module} imports from a higher layer: {upward}"


def test_ground_layer_imports_only_itself() -> None:
    for module, path in _modules():
        if _layer(module) == 0:
            others = [n for n in _imports(path, module) if _layer(n) != 0]
            assert not others, f"{module} imports {others}"


def test_the_rule_catches_an_upward_import(tmp_path: Path) -> None:
    bad = tmp_path / "mod.py"
    bad.write_text("from hri.pipeline.config import CellConfig\nimport hri.evaluation.perception\n")
    names = _imports(bad, "control.mod")
    assert [_layer(n) for n in names] == [2, 3]
    assert all(_layer(n) > _layer("control.mod") for n in names)  # type: ignore[operator]


def test_only_the_command_layer_builds_visualisation() -> None:
    """The pipeline takes sink factories; it never imports the rerun sink itself."""
    for module, path in _modules():
        if module.startswith(("hri.pipeline", "hri.transport", "perception", "control")):
            viz = [n for n in _imports(path, module) if n.startswith("hri.viz")]
            assert not viz, f"{module} imports {viz}"
