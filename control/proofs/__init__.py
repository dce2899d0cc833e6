"""Machine-checked safety: obligations about the controller model, discharged with Z3.

``hri prove`` collects every registered `Obligation` (see `registry`) and proves each one by
checking that its negation is unsatisfiable. The obligations are built from the symbolic
functions in `control.motion.model`, so controller, proof and KeYmaera X export share one source.
"""

from __future__ import annotations

from control.proofs.obligation import Claim, Obligation, ObligationResult, Replay, discharge
from control.proofs.registry import Registry, all_obligations, default_registry, register

__all__ = [
    "Claim",
    "Obligation",
    "ObligationResult",
    "Registry",
    "Replay",
    "all_obligations",
    "default_registry",
    "discharge",
    "register",
]
