"""Where the data sets are: ``$HRI_DATA_DIR``, else ``datasets/`` below the current directory.

The data sets are built from registry packages by ``datasets/build.py`` in a clone, not shipped
in the installed package; run from the clone's root or point ``HRI_DATA_DIR`` at them.
"""

from __future__ import annotations

import os
from pathlib import Path


def data_dir() -> Path:
    """Return the folder holding the data sets (``pose2sim_balancing``, ``stereodemo_oakd``)."""
    return Path(os.environ.get("HRI_DATA_DIR", "datasets"))


def demo_recording() -> Path:
    """Return the bundled Pose2Sim Balancing recording's folder."""
    return data_dir() / "pose2sim_balancing"
