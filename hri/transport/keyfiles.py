"""The cell's key folder: one secret key file per role, mode 0600, outside any repository.

Default place: ``$XDG_STATE_HOME/hri/<cell>/keys`` (``~/.local/state/…`` without it), or
``[transport].key_dir``. The first start of the cell (`hri run`, or `hri node` alone) creates
every role's key at once; later starts only read. Another host of the cell gets a copy of the
files its nodes need (its own role's key, and the keys of the roles it listens to): a key
created there would sign frames nobody else accepts. A file readable by anyone but its owner, or
owned by another user, is refused. Key material is never logged.
"""

from __future__ import annotations

import contextlib
import logging
import os
import secrets
import stat
import tempfile
from collections.abc import Mapping
from pathlib import Path

from hri.core.errors import ConfigError
from hri.transport.auth import KEY_BYTES, CellKeys
from hri.transport.config import NodeRole, TransportConfig

__all__ = ["DICTIONARY_NAME", "check", "default_key_dir", "key_dir", "load_or_create",
           "write_dictionary"]

log = logging.getLogger("hri.transport")

SUFFIX = ".key"
DICTIONARY_NAME = "zenoh-users.txt"


def default_key_dir(cell: str, env: Mapping[str, str]) -> Path:
    """``$XDG_STATE_HOME/hri/<cell>/keys``, else ``~/.local/state/hri/<cell>/keys``."""
    state = env.get("XDG_STATE_HOME")
    base = Path(state) if state else Path(env.get("HOME") or Path.home()) / ".local" / "state"
    return base / "hri" / cell / "keys"


def key_dir(config: TransportConfig, env: Mapping[str, str] | None = None) -> Path:
    """Return the key folder of ``config``'s cell (``key_dir``, else the default)."""
    if config.key_dir is not None:
        return config.key_dir
    return default_key_dir(config.cell, os.environ if env is None else env)


def _inside_repository(path: Path) -> Path | None:
    for parent in (path, *path.parents):
        if (parent / ".git").exists():
            return parent
    return None


def _write_secret(path: Path, text: str) -> None:
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(fd, "w", encoding="ascii") as f:
        f.write(text)


def _create_all(directory: Path) -> None:
    """Write every role's key into a fresh folder, then move it into place in one step."""
    directory.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
    tmp = Path(tempfile.mkdtemp(prefix=".keys-", dir=directory.parent))  # mode 0700
    try:
        for role in NodeRole:
            _write_secret(tmp / f"{role.value}{SUFFIX}", secrets.token_hex(KEY_BYTES) + "\n")
        try:
            tmp.rename(directory)  # fails when another starter won the race: use its keys
        except OSError:
            if not any(directory.glob(f"*{SUFFIX}")):
                raise
    finally:
        if tmp.exists():
            for f in tmp.iterdir():
                f.unlink()
            tmp.rmdir()
    log.info("created the cell's keys", extra={"key_dir": str(directory),
                                               "roles": [r.value for r in NodeRole]})


def _read_key(path: Path) -> bytes:
    st = path.stat()
    mode = stat.S_IMODE(st.st_mode)
    if mode & 0o077:
        raise ConfigError(f"key file {path} has mode {mode:04o}; accepted: 0600 (owner only): "
                          f"chmod 600 {path}")
    if st.st_uid != os.getuid():
        raise ConfigError(f"key file {path} belongs to user id {st.st_uid}, not to this user "
                          f"({os.getuid()}); accepted: the cell's own files")
    text = path.read_text(encoding="ascii", errors="replace").strip()
    try:
        key = bytes.fromhex(text)
    except ValueError:
        key = b""
    if len(key) != KEY_BYTES:
        raise ConfigError(f"key file {path} does not hold a key; accepted: {2 * KEY_BYTES} hex "
                          "digits (delete the folder on every host to make new keys)")
    return key


def _read_all(cell: str, directory: Path) -> CellKeys:
    keys: dict[NodeRole, bytes] = {}
    for role in NodeRole:
        path = directory / f"{role.value}{SUFFIX}"
        if path.is_file():
            keys[role] = _read_key(path)
    return CellKeys(cell, keys, origin=str(directory))


def _check_place(directory: Path) -> bool:
    """Refuse a folder the keys may not live in; True when it already holds keys."""
    repo = _inside_repository(directory)
    if repo is not None:
        raise ConfigError(f"[transport].key_dir {directory} lies inside the repository {repo}; "
                          "keys must never be committed: accepted: a folder outside any "
                          "repository (default $XDG_STATE_HOME/hri/<cell>/keys)")
    if directory.exists() and not directory.is_dir():
        raise ConfigError(f"[transport].key_dir {directory} is a file; accepted: a folder")
    if directory.is_dir() and any(directory.glob(f"*{SUFFIX}")):
        return True
    if directory.is_dir() and any(directory.iterdir()):
        raise ConfigError(f"[transport].key_dir {directory} holds files but no keys; "
                          "accepted: the cell's key folder, or an absent or empty one "
                          "(the keys are created there)")
    return False


def check(cell: str, directory: Path) -> None:
    """Raise what `load_or_create` would refuse, creating nothing (`hri run --check`)."""
    directory = directory.expanduser().absolute()
    if _check_place(directory):
        _read_all(cell, directory)


def load_or_create(cell: str, directory: Path) -> CellKeys:
    """Read the cell's keys from ``directory``, creating all of them at the first start."""
    directory = directory.expanduser().absolute()
    if not _check_place(directory):
        if directory.is_dir():
            directory.rmdir()  # empty: made afresh in one step
        _create_all(directory)
    return _read_all(cell, directory)


def write_dictionary(keys: CellKeys, directory: Path) -> Path:
    """Write the router's user dictionary (mode 0600) into ``directory``; returns its path."""
    path = directory / DICTIONARY_NAME
    tmp = directory / f".{DICTIONARY_NAME}.{os.getpid()}"
    with contextlib.suppress(FileNotFoundError):
        tmp.unlink()
    _write_secret(tmp, keys.dictionary())
    tmp.replace(path)
    return path
