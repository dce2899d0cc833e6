"""Random blocks-world tasks for the planner benchmark, larger than the shipped IPC ones.

Initial and goal states are drawn uniformly among all states of n blocks (Slaney and
Thiébaux, "Blocks World revisited", 2001): the number of states with k towers is the Lah
number L(n, k) = C(n-1, k-1)·n!/k!, so k is drawn with weight L(n, k), then a random order of
the blocks is cut into k towers at k-1 distinct random gaps (each unordered set of towers
arises from exactly k! orders and cuts). The goal lists the goal state's `on` atoms, as the
IPC 2000 tasks do.
"""

from __future__ import annotations

from math import comb, factorial

import numpy as np

from hri.core.errors import ConfigError

Towers = list[list[str]]  # bottom block first


def lah(n: int, k: int) -> int:
    """Count the blocks-world states of n blocks with exactly k towers (1 <= k <= n)."""
    return comb(n - 1, k - 1) * factorial(n) // factorial(k)


def random_state(blocks: list[str], rng: np.random.Generator) -> Towers:
    """Draw a state uniformly among all states of these blocks, as towers."""
    n = len(blocks)
    weights = [lah(n, k) for k in range(1, n + 1)]
    # Exact integer sampling: the weights overflow floats for n > 170.
    pick = int(rng.integers(0, 2**62)) * sum(weights) // 2**62
    k = 1
    for w in weights:
        if pick < w:
            break
        pick -= w
        k += 1
    order = [blocks[i] for i in rng.permutation(n)]
    cuts = sorted(int(c) for c in rng.choice(np.arange(1, n), size=k - 1, replace=False))
    bounds = [0, *cuts, n]
    return [order[a:b] for a, b in zip(bounds[:-1], bounds[1:], strict=True)]


def problem_text(n_blocks: int, seed: int) -> str:
    """Write the PDDL problem `blocks-<n>-seed<seed>` for the IPC 2000 blocks domain."""
    if n_blocks < 2:
        raise ConfigError(f"random blocks tasks need at least 2 blocks, got {n_blocks}")
    rng = np.random.default_rng(seed)
    blocks = [f"b{i}" for i in range(1, n_blocks + 1)]
    init, goal = random_state(blocks, rng), random_state(blocks, rng)
    facts = ["(handempty)"]
    for tower in init:
        facts.append(f"(ontable {tower[0]})")
        facts.extend(f"(on {up} {down})" for down, up in zip(tower, tower[1:], strict=False))
        facts.append(f"(clear {tower[-1]})")
    goals = [f"(on {up} {down})" for tower in goal
             for down, up in zip(tower, tower[1:], strict=False)]
    if not goals:  # every block on the table: say so (an empty goal would be trivial)
        goals = [f"(ontable {tower[0]})" for tower in goal]
    return (f"(define (problem blocks-{n_blocks}-seed{seed})\n(:domain blocks)\n"
            f"(:objects {' '.join(blocks)} - block)\n(:init {' '.join(facts)})\n"
            f"(:goal (and {' '.join(goals)})))\n")
