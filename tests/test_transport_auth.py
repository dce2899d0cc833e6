"""Sender authentication: the MAC trailer, the one legitimate role per key, the cell's key files."""

from __future__ import annotations

import os
import stat
import subprocess
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hri.core.errors import ConfigError
from hri.core.messages import Heartbeat, MessageError, SpeedCommand
from hri.transport.auth import (
    KEY_BYTES,
    TRAILER_SIZE,
    CellKeys,
    Signer,
    Verifier,
    sender_role,
)
from hri.transport.codec import decode_envelope, encode
from hri.transport.config import NodeRole
from hri.transport.keyfiles import default_key_dir, load_or_create, write_dictionary
from hri.transport.keys import Topic, key_expr

CELL = "authcell"
KEYS = CellKeys.generate(CELL)
SESSION = bytes(range(16))
COMMAND_KEY = key_expr(CELL, Topic.COMMAND)
FRAME = encode(SpeedCommand(stamp_s=1.0, time_scale=0.5, link_speed=np.ones(7)), source=3, seq=1)


def seal(frame: bytes = FRAME, *, keys: CellKeys = KEYS, role: NodeRole = NodeRole.CONTROLLER,
         key: str = COMMAND_KEY) -> bytes:
    return Signer(keys, role, SESSION).for_key(key).seal(frame)


def open_(data: bytes, key: str = COMMAND_KEY,
          expected: NodeRole | None = NodeRole.CONTROLLER) -> bytes:
    frame, sender = Verifier(KEYS).open(data, key, expected)
    assert sender.session == SESSION
    return bytes(frame)


def reason(data: bytes, key: str = COMMAND_KEY,
           expected: NodeRole | None = NodeRole.CONTROLLER) -> str:
    with pytest.raises(MessageError) as err:
        open_(data, key, expected)
    return err.value.reason


def test_a_sealed_frame_opens_to_itself_and_decodes() -> None:
    data = seal()
    assert len(data) == len(FRAME) + TRAILER_SIZE
    assert open_(data) == FRAME
    frame, sender = Verifier(KEYS).open(data, COMMAND_KEY, NodeRole.CONTROLLER)
    assert sender.role is NodeRole.CONTROLLER
    assert decode_envelope(frame).message == decode_envelope(FRAME).message


def test_every_forgery_is_refused_with_its_reason() -> None:
    assert reason(FRAME) == "unsigned"  # what an attacker without keys publishes
    assert reason(b"") == "unsigned"
    # an insider signing as itself where only the controller may send
    assert reason(seal(role=NodeRole.PERCEPTION)) == "wrong_sender"
    assert reason(seal(), expected=None) == "wrong_sender"
    assert reason(seal(keys=CellKeys.generate(CELL))) == "bad_mac"  # the cell's name, not its keys
    # the same key bytes in another cell: the cell is bound into the MAC
    other_cell = CellKeys("othercell", {NodeRole.CONTROLLER: KEYS.key(NodeRole.CONTROLLER)})
    assert reason(seal(keys=other_cell)) == "bad_mac"
    # a frame signed for another key expression (topic) is not valid on this one
    assert reason(seal(key=key_expr(CELL, Topic.SPEED_LIMITS))) == "bad_mac"
    # a claimed role byte changed after signing
    data = bytearray(seal())
    data[-TRAILER_SIZE + 3] = 2  # perception's id
    assert reason(bytes(data)) == "wrong_sender"


@settings(max_examples=200, deadline=None)
@given(st.data())
def test_any_flipped_bit_or_cut_is_refused(data: st.DataObject) -> None:
    sealed = seal()
    i = data.draw(st.integers(0, len(sealed) * 8 - 1))
    flipped = bytearray(sealed)
    flipped[i // 8] ^= 1 << (i % 8)
    assert reason(bytes(flipped)) in ("unsigned", "wrong_sender", "bad_mac")
    cut = data.draw(st.integers(0, len(sealed) - 1))
    assert reason(sealed[:cut]) in ("unsigned", "bad_mac")


def test_the_legitimate_role_of_each_key() -> None:
    assert sender_role(Topic.HITBOXES, key_expr(CELL, Topic.HITBOXES)) is NodeRole.SAFETY
    assert sender_role(Topic.SAFETY_MAP, key_expr(CELL, Topic.SAFETY_MAP)) is NodeRole.SAFETY
    assert sender_role(Topic.COMMAND, COMMAND_KEY) is NodeRole.CONTROLLER
    assert sender_role(Topic.SKELETONS, key_expr(CELL, Topic.SKELETONS)) is NodeRole.PERCEPTION
    assert sender_role(Topic.ARM_STATE, key_expr(CELL, Topic.ARM_STATE)) is NodeRole.SIMULATION
    hb = key_expr(CELL, Topic.HEARTBEAT, "perception")
    assert sender_role(Topic.HEARTBEAT, hb) is NodeRole.PERCEPTION
    assert sender_role(Topic.HEARTBEAT, key_expr(CELL, Topic.HEARTBEAT, "mallory")) is None
    beat = encode(Heartbeat(node="perception", stamp_s=1.0))
    assert reason(seal(beat, role=NodeRole.RECORDER, key=hb), hb, NodeRole.PERCEPTION) \
        == "wrong_sender"


def test_keys_are_never_shown() -> None:
    text = repr(KEYS) + str(KEYS) + repr(KEYS.zenoh_credentials(NodeRole.SAFETY))
    for role in NodeRole:
        assert KEYS.key(role).hex() not in text
    assert KEYS.zenoh_credentials(NodeRole.SAFETY).password not in text


def test_a_node_without_a_roles_key_says_which_and_where() -> None:
    partial = CellKeys(CELL, {NodeRole.SAFETY: KEYS.key(NodeRole.SAFETY)}, origin="/keys")
    with pytest.raises(ConfigError, match=r"no key of role 'controller' for cell 'authcell' "
                       r"\(/keys\); held: safety"):
        partial.key(NodeRole.CONTROLLER)
    assert Verifier(partial).open(seal(role=NodeRole.SAFETY, keys=KEYS), COMMAND_KEY,
                                  NodeRole.SAFETY)[1].role is NodeRole.SAFETY
    with pytest.raises(MessageError, match="holds no key of role 'controller'"):
        Verifier(partial).open(seal(), COMMAND_KEY, NodeRole.CONTROLLER)


# --- the key folder -------------------------------------------------------------------------

def test_keys_are_made_once_owner_only(tmp_path: Path) -> None:
    folder = tmp_path / "state" / "hri" / CELL / "keys"
    keys = load_or_create(CELL, folder)
    assert keys.roles == frozenset(NodeRole)
    assert stat.S_IMODE(folder.stat().st_mode) == 0o700
    files = sorted(folder.iterdir())
    assert [f.name for f in files] == sorted(f"{r.value}.key" for r in NodeRole)
    for f in files:
        assert stat.S_IMODE(f.stat().st_mode) == 0o600
        assert len(bytes.fromhex(f.read_text().strip())) == KEY_BYTES
    again = load_or_create(CELL, folder)  # a later start reads the same keys
    assert all(again.key(r) == keys.key(r) for r in NodeRole)
    assert len({keys.key(r) for r in NodeRole}) == len(NodeRole)  # one per role
    users = write_dictionary(keys, folder)
    assert stat.S_IMODE(users.stat().st_mode) == 0o600
    assert users.read_text() == keys.dictionary()


def test_a_copied_subset_is_what_another_host_holds(tmp_path: Path) -> None:
    first = load_or_create(CELL, tmp_path / "a")
    (tmp_path / "b").mkdir(mode=0o700)
    for role in ("perception", "safety"):
        src = tmp_path / "a" / f"{role}.key"
        dst = tmp_path / "b" / f"{role}.key"
        dst.write_text(src.read_text())
        dst.chmod(0o600)
    other = load_or_create(CELL, tmp_path / "b")
    assert other.roles == {NodeRole.PERCEPTION, NodeRole.SAFETY}  # nothing made up
    assert other.key(NodeRole.SAFETY) == first.key(NodeRole.SAFETY)


def test_key_files_others_can_read_are_refused(tmp_path: Path) -> None:
    load_or_create(CELL, tmp_path / "keys")
    (tmp_path / "keys" / "safety.key").chmod(0o644)
    with pytest.raises(ConfigError, match=r"safety.key has mode 0644; accepted: 0600 "
                       r"\(owner only\): chmod 600"):
        load_or_create(CELL, tmp_path / "keys")


def test_a_damaged_key_file_is_refused(tmp_path: Path) -> None:
    load_or_create(CELL, tmp_path / "keys")
    (tmp_path / "keys" / "safety.key").write_text("not hex\n")
    with pytest.raises(ConfigError, match="does not hold a key; accepted: 64 hex digits"):
        load_or_create(CELL, tmp_path / "keys")


def test_keys_inside_a_repository_are_refused(tmp_path: Path) -> None:
    subprocess.run(["git", "init", "-q", str(tmp_path / "repo")], check=True)
    with pytest.raises(ConfigError, match="lies inside the repository .*repo; keys must never "
                       "be committed"):
        load_or_create(CELL, tmp_path / "repo" / "configs" / "keys")
    assert not (tmp_path / "repo" / "configs").exists()


def test_a_folder_with_other_files_is_not_taken_over(tmp_path: Path) -> None:
    (tmp_path / "keys").mkdir()
    (tmp_path / "keys" / "notes.txt").write_text("mine")
    with pytest.raises(ConfigError, match="holds files but no keys"):
        load_or_create(CELL, tmp_path / "keys")


def test_default_key_folder_is_the_users_state_folder() -> None:
    assert default_key_dir("c1", {"XDG_STATE_HOME": "/s", "HOME": "/h"}) == \
        Path("/s/hri/c1/keys")
    assert default_key_dir("c1", {"HOME": "/h"}) == Path("/h/.local/state/hri/c1/keys")
    assert os.environ["XDG_STATE_HOME"] not in str(Path(__file__).resolve())  # conftest's


def test_the_check_refuses_what_loading_would_and_creates_nothing(tmp_path: Path) -> None:
    from hri.transport.keyfiles import check

    check(CELL, tmp_path / "keys")  # absent: the first start will make them
    assert not (tmp_path / "keys").exists()
    subprocess.run(["git", "init", "-q", str(tmp_path / "repo")], check=True)
    with pytest.raises(ConfigError, match="inside the repository"):
        check(CELL, tmp_path / "repo" / "keys")
    load_or_create(CELL, tmp_path / "keys")
    (tmp_path / "keys" / "controller.key").chmod(0o640)
    with pytest.raises(ConfigError, match="controller.key has mode 0640"):
        check(CELL, tmp_path / "keys")
