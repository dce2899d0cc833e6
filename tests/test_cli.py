from __future__ import annotations

import subprocess
import sys

import pytest

from hri.cli.main import COMMANDS, build_parser, main


def test_every_subcommand_has_help(capsys: pytest.CaptureFixture[str]) -> None:
    parser = build_parser()
    sub_actions = [a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction"]
    assert sub_actions, "no subcommands registered"
    names = list(sub_actions[0].choices)  # type: ignore[attr-defined]
    assert len(names) >= len(COMMANDS)
    for name in names:
        with pytest.raises(SystemExit) as exc:
            main([name, "--help"])
        assert exc.value.code == 0
        out = capsys.readouterr().out
        assert "usage: hri " + name in out


def test_entry_point_runs_as_module() -> None:
    proc = subprocess.run([sys.executable, "-m", "hri", "--help"], capture_output=True,
                          text=True, check=False)
    assert proc.returncode == 0
    assert "bench" in proc.stdout


HEAVY = ("scipy", "cv2", "mujoco", "zenoh", "torch", "onnxruntime", "openvino",
         "perception.people", "hri.evaluation.perception", "hri.pipeline.replay")


def test_parser_build_imports_no_heavy_module() -> None:
    code = ("import sys; from hri.cli.main import build_parser; build_parser(); "
            f"print(','.join(m for m in {HEAVY!r} if m in sys.modules))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    assert proc.stdout.strip() == ""


@pytest.mark.parametrize(("family", "member", "module_name", "option"), [
    ("bench", "e2e", "hri.evaluation.bench.e2e", "--seconds"),
    ("eval", "perception", "hri.evaluation.perception", "--backend"),
])
def test_family_member_gets_its_options_and_help_when_chosen(
        capsys: pytest.CaptureFixture[str], family: str, member: str, module_name: str,
        option: str) -> None:
    import importlib

    with pytest.raises(SystemExit) as exc:
        main([family, member, "--help"])
    assert exc.value.code == 0
    out = capsys.readouterr().out
    assert option in out
    with pytest.raises(SystemExit):
        main([family, "--help"])
    listing = capsys.readouterr().out
    first_line = (importlib.import_module(module_name).__doc__ or "").strip().split()[:4]
    assert " ".join(first_line) in " ".join(listing.split())
