"""Command-line options shared by `hri demo`, `hri replay` and `hri run` (rerun outputs, config)."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from pathlib import Path
from typing import Any


def add_rerun_arguments(parser: argparse.ArgumentParser, default_file: Path | None) -> None:
    """Add ``--rerun FILE``, ``--rerun-spawn`` and ``--rerun-serve PORT``."""
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--rerun", type=Path, default=default_file, metavar="FILE",
                       help="write the rerun recording to FILE"
                       + (f" (default: {default_file})" if default_file else ""))
    group.add_argument("--rerun-spawn", action="store_true",
                       help="stream to a local rerun viewer instead of a file")
    group.add_argument("--rerun-serve", type=int, default=None, metavar="PORT",
                       help="serve the recording over gRPC on 127.0.0.1:PORT")
    parser.add_argument("--no-rerun", action="store_true", help="record nothing")


def add_config_argument(parser: argparse.ArgumentParser, required: bool = False) -> None:
    """Add ``--config cell.toml``."""
    parser.add_argument("--config", type=Path, default=None, required=required,
                        metavar="CELL.toml", help="cell configuration (default: built-in "
                        "defaults, the demo cell)")


class RerunSinks:
    """Builds the rerun sinks of a run from the ``--rerun*`` options and closes them after it.

    The command layer is the only place visualisation is built: the pipeline takes the
    factory (``sink(scene)``) and never imports the viewer.
    """

    def __init__(self, args: argparse.Namespace, application_id: str, recording_id: str,
                 default_file: Path | None = None) -> None:
        self.path: Path | None = getattr(args, "rerun", default_file)
        self.spawn = bool(getattr(args, "rerun_spawn", False))
        self.serve_port: int | None = getattr(args, "rerun_serve", None)
        self.wanted = not getattr(args, "no_rerun", False) and (
            self.path is not None or self.spawn or self.serve_port is not None)
        self.application_id = application_id
        self.recording_id = recording_id
        self._sinks: list[Any] = []

    @property
    def file(self) -> Path | None:
        """The recording file written (None when streaming or recording nothing)."""
        return self.path if self.wanted and not (self.spawn or self.serve_port) else None

    def factory(self) -> Callable[[Any], Any] | None:
        """Return ``make(scene) -> RerunSink`` for the pipeline, or None to record nothing."""
        if not self.wanted:
            return None

        def make(scene: Any) -> Any:
            from hri.viz.sink import RerunSink

            sink = RerunSink(scene.robot, scene.source.rig, path=self.file, spawn=self.spawn,
                             serve_port=self.serve_port, application_id=self.application_id,
                             recording_id=self.recording_id)
            self._sinks.append(sink)
            return sink

        return make

    def __enter__(self) -> RerunSinks:
        return self

    def __exit__(self, *exc: object) -> None:
        for sink in self._sinks:
            sink.close()
