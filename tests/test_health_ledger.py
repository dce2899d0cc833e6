"""The health watcher's state machine (`HealthLedger`) fed evidence in the orders zenoh may
deliver it under load: no zenoh and no timing, the watcher's time is given with each piece.

The real-zenoh counterparts are in tests/test_transport.py (a token arriving and leaving, a
killed process) and tests/test_transport_attacks.py (a forged token)."""

from __future__ import annotations

from collections.abc import Iterable

from hri.core.messages import Heartbeat, NodeState
from hri.transport.health import (
    HEARTBEAT_PERIOD_S,
    REVIVE_HOLD_S,
    REVIVE_SEQ,
    HealthEvent,
    HealthLedger,
    Stream,
)

NODE = "perception"
S: Stream = (b"session-a", 11)  # one AliveToken: the signing session, the publisher's source
RESTARTED: Stream = (b"session-a", 12)  # a new AliveToken on the same session
DT = 1 / 16  # about a heartbeat period (HEARTBEAT_PERIOD_S), exact in binary: sums stay exact
assert abs(DT - HEARTBEAT_PERIOD_S) < 0.02


def beat(seq: int, state: NodeState = NodeState.OK) -> Heartbeat:
    return Heartbeat(node=NODE, stamp_s=seq * DT, state=state, seq=seq)


def feed(ledger: HealthLedger, stream: Stream, seqs: Iterable[int], t_s: float,
         dt_s: float = DT) -> tuple[list[tuple[bool, str]], float]:
    """OK heartbeats ``seqs`` of ``stream`` from ``t_s``, ``dt_s`` apart; (events, next time)."""
    events: list[tuple[bool, str]] = []
    for seq in seqs:
        e = ledger.heartbeat(beat(seq), stream, t_s)
        if e is not None:
            events.append((e.alive, e.cause))
        t_s += dt_s
    return events, t_s


def pairs(events: Iterable[HealthEvent | None]) -> list[tuple[bool, str]]:
    return [(e.alive, e.cause) for e in events if e is not None]


def started(t_s: float = 0.0, n: int = 10) -> tuple[HealthLedger, float]:
    ledger = HealthLedger()
    events, t_s = feed(ledger, S, range(n), t_s)
    assert events == [(True, "heartbeat")]
    return ledger, t_s


def test_heartbeats_queued_behind_the_token_delete_do_not_revive_a_closing_node() -> None:
    # The CI failure: close() sent the last heartbeats, STOPPING, then withdrew the token; the
    # token's DELETE overtook the queued frames. Those heartbeats were sent before STOPPING.
    ledger, t = started()
    assert pairs([ledger.token_gone(NODE, t)]) == [(False, "token_gone")]
    late = range(10, 10 + 3 * REVIVE_SEQ)  # far more than REVIVE_SEQ numbers on
    assert feed(ledger, S, late, t, dt_s=0.0)[0] == []  # a burst, as a flushed queue comes
    assert ledger.heartbeat(beat(late[-1] + 1, NodeState.STOPPING), S, t) is None
    assert ledger.alive() == frozenset()
    # ... however slowly the queue drains
    ledger, t = started()
    ledger.token_gone(NODE, t)
    events, t = feed(ledger, S, range(10, 10 + round(3 * REVIVE_HOLD_S / DT)), t)
    assert events == []
    assert ledger.heartbeat(beat(99, NodeState.STOPPING), S, t) is None
    assert ledger.alive() == frozenset()


def test_a_restarted_node_is_alive_at_once_and_its_old_streams_tail_is_ignored() -> None:
    ledger, t = started()
    ledger.token_gone(NODE, t)
    # a new publisher instance: alive on its first heartbeat (its token's PUT may come later)
    assert pairs([ledger.heartbeat(beat(0), RESTARTED, t)]) == [(True, "heartbeat")]
    # the old instance's queued heartbeats and its STOPPING arrive after: no change
    assert feed(ledger, S, range(10, 20), t, dt_s=0.0)[0] == []
    assert ledger.heartbeat(beat(20, NodeState.STOPPING), S, t) is None
    assert ledger.alive() == frozenset({NODE})
    ledger.token_declared(NODE)
    assert pairs(ledger.expire(t + 0.5, timeout_s=1.0)) == []
    # a new session likewise
    ledger.token_gone(NODE, t)
    assert pairs([ledger.heartbeat(beat(0), (b"session-b", 11), t)]) == [(True, "heartbeat")]


def test_stopping_then_the_token_delete_is_one_departure() -> None:
    ledger, t = started()
    assert pairs([ledger.heartbeat(beat(10, NodeState.STOPPING), S, t)]) == [(False, "stopping")]
    assert ledger.token_gone(NODE, t) is None
    # the stream is finished: nothing of it counts again, however late or numbered
    assert feed(ledger, S, range(11, 11 + round(3 * REVIVE_HOLD_S / DT)), t)[0] == []
    assert ledger.alive() == frozenset()


def test_a_stopping_that_comes_after_the_delete_finishes_the_stream() -> None:
    ledger, t = started()
    ledger.token_gone(NODE, t)
    assert ledger.heartbeat(beat(10, NodeState.STOPPING), S, t) is None
    ledger.token_declared(NODE)  # even with a token (anyone may declare one)
    assert feed(ledger, S, range(11, 11 + round(3 * REVIVE_HOLD_S / DT)), t)[0] == []


def test_a_hung_node_is_revived_by_its_own_stream_only_after_the_hold() -> None:
    ledger, t = started()
    t += 1.5
    assert pairs(ledger.expire(t, timeout_s=1.0)) == [(False, "timeout")]
    # heartbeats in flight when it went: fewer than REVIVE_SEQ numbers on
    assert feed(ledger, S, range(10, 9 + REVIVE_SEQ), t, dt_s=0.0)[0] == []
    # the stream beats again; it is alive once it has kept beating for REVIVE_HOLD_S
    n = round(REVIVE_HOLD_S / DT)
    events, t2 = feed(ledger, S, range(20, 20 + n), t)
    assert events == []
    assert pairs([ledger.heartbeat(beat(20 + n), S, t2)]) == [(True, "heartbeat")]


def test_a_backlog_flushed_after_a_timeout_does_not_revive_before_its_stopping() -> None:
    # A stalled link: the watcher timed the node out; then the node closed, and its queued
    # heartbeats and STOPPING arrive together, in order, before the token's DELETE.
    ledger, t = started()
    t += 1.5
    ledger.expire(t, timeout_s=1.0)
    backlog = range(10, 10 + round(2 * REVIVE_HOLD_S / DT))  # sent over two holds, one burst
    assert feed(ledger, S, backlog, t, dt_s=0.0)[0] == []
    assert ledger.heartbeat(beat(backlog[-1] + 1, NodeState.STOPPING), S, t) is None
    assert ledger.token_gone(NODE, t) is None
    assert ledger.alive() == frozenset()


def test_a_gap_in_the_reviving_stream_restarts_the_hold() -> None:
    ledger, t = started()
    t += 1.5
    ledger.expire(t, timeout_s=1.0)
    events, t = feed(ledger, S, range(20, 25), t)  # beats briefly ...
    assert events == []
    t += 2 * REVIVE_HOLD_S  # ... stalls again ...
    assert ledger.heartbeat(beat(25), S, t) is None  # ... one beat is not enough after a gap
    n = round(REVIVE_HOLD_S / DT)
    events, t = feed(ledger, S, range(26, 26 + n), t + DT)
    assert events[-1:] == [(True, "heartbeat")] and len(events) == 1


def test_after_a_token_delete_the_same_stream_revives_only_with_its_token_back() -> None:
    # A client whose router link dropped: the router withdrew its token; on reconnection the
    # token is declared again and the same stream beats on.
    ledger, t = started()
    ledger.token_gone(NODE, t)
    events, t = feed(ledger, S, range(10, 10 + round(2 * REVIVE_HOLD_S / DT)), t)
    assert events == [] and ledger.token_withdrawn(NODE)
    ledger.token_declared(NODE)
    assert not ledger.token_withdrawn(NODE)
    n = round(REVIVE_HOLD_S / DT)
    events, t = feed(ledger, S, range(100, 101 + n), t)
    assert events == [(True, "heartbeat")]


def test_a_closed_link_kills_and_frames_in_flight_do_not_revive() -> None:
    ledger, t = started()
    assert pairs(ledger.link_closed(b"session-b", t)) == []  # another session's link
    assert pairs(ledger.link_closed(S[0], t)) == [(False, "link_closed")]
    assert feed(ledger, S, range(10, 9 + REVIVE_SEQ), t, dt_s=0.0)[0] == []
    assert ledger.alive() == frozenset()


def test_an_old_tokens_delete_after_a_restart_counts_and_the_new_stream_comes_back() -> None:
    # zenoh may deliver the old token's DELETE after the new instance's first heartbeat; a
    # DELETE cannot say whose it is, so it counts (the arm brakes), and the new stream comes
    # back like any stream after a DELETE: with its token declared, after the hold.
    ledger, t = started()
    ledger.heartbeat(beat(10, NodeState.STOPPING), S, t)
    assert pairs([ledger.heartbeat(beat(0), RESTARTED, t)]) == [(True, "heartbeat")]
    assert pairs([ledger.token_gone(NODE, t)]) == [(False, "token_gone")]
    ledger.token_declared(NODE)  # the new instance's token
    n = round(REVIVE_HOLD_S / DT)
    events, t = feed(ledger, RESTARTED, range(1, 1 + REVIVE_SEQ + n), t)
    assert events == [(True, "heartbeat")]
