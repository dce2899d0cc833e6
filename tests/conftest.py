"""Suite-wide settings: no analytics, headless MuJoCo, keys off the home folder, no silent
skips in CI."""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile

import pytest

os.environ.setdefault("RERUN_ANALYTICS", "0")
os.environ.setdefault("MUJOCO_GL", "egl")
# Cells started by tests (and the node processes they spawn) keep their keys here, not in the
# developer's ~/.local/state (`hri.transport.keyfiles`).
_STATE = tempfile.mkdtemp(prefix="hri-test-state-")
os.environ["XDG_STATE_HOME"] = _STATE
atexit.register(shutil.rmtree, _STATE, ignore_errors=True)


@pytest.hookimpl(trylast=True)
def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    # Tests skip themselves when data or a tool is missing (a developer's partial set-up); CI
    # installs everything, so a skip there means a broken install step: fail the run.
    if os.environ.get("CI", "").lower() not in ("1", "true", "yes"):
        return
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    skipped = reporter.stats.get("skipped", []) if reporter is not None else []
    if skipped and session.exitstatus == 0:
        reporter.write_line(f"CI: {len(skipped)} test(s) skipped; in CI every test must run "
                            "(is a set-up step missing?)", red=True)
        session.exitstatus = 1
