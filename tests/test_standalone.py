"""The repository stands alone: no file reads or links anything beside the clone."""

from __future__ import annotations

from pathlib import Path

from control.planning.domains import BENCHMARKS

ROOT = Path(__file__).resolve().parents[1]
SKIP = {".venv", ".git", "build", ".cache", "__pycache__", ".mypy_cache", ".ruff_cache",
        ".hypothesis", "videos", "keypoints2d"}
SUFFIXES = {".py", ".md", ".toml", ".sh", ".json", ".cfg", ".txt", ".yml", ".yaml"}


def _text_files() -> list[Path]:
    out = []
    stack = [ROOT]
    while stack:
        folder = stack.pop()
        for p in folder.iterdir():
            if p.is_dir():
                if p.name not in SKIP and not p.name.endswith(".egg-info"):
                    stack.append(p)
            elif p.suffix in SUFFIXES:
                out.append(p)
    return out


def test_no_file_points_beside_the_clone() -> None:
    needle = "../" + "shared"  # split so this file does not match itself
    hits = [str(p.relative_to(ROOT)) for p in _text_files()
            if needle in p.read_text(encoding="utf-8", errors="replace")]
    assert len(_text_files()) > 100
    assert hits == []


def test_the_planning_benchmarks_ship_with_the_package() -> None:
    blocks = sorted((BENCHMARKS / "ipc2000-blocks").glob("task*.pddl"))
    gripper = sorted((BENCHMARKS / "ipc1998-gripper").glob("task*.pddl"))
    assert (len(blocks), len(gripper)) == (35, 20)
    assert (BENCHMARKS / "ipc2000-blocks" / "domain.pddl").is_file()
    assert (BENCHMARKS / "ipc1998-gripper" / "domain.pddl").is_file()
    readme = (BENCHMARKS / "README.md").read_text()
    assert "Provenance" in readme and "Licence" in readme
    assert (BENCHMARKS / "COPYING.pyperplan").is_file()
