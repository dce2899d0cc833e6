"""Built-in PDDL domains (the blocks world the demo plans in) and the shipped IPC benchmarks."""

from __future__ import annotations

from pathlib import Path

BENCHMARKS = Path(__file__).resolve().parent / "benchmarks"
"""The IPC planning benchmarks shipped as package data: ipc2000-blocks/, ipc1998-gripper/."""

# The 4-operator blocks world of IPC 2000 (the STRIPS + typing fragment of
# benchmarks/ipc2000-blocks/domain.pddl), as text so the demo needs no file.
BLOCKS_DOMAIN = """
(define (domain blocks)
  (:requirements :strips :typing)
  (:types block)
  (:predicates (on ?x - block ?y - block) (ontable ?x - block) (clear ?x - block)
               (handempty) (holding ?x - block))
  (:action pick-up :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x - block)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x - block ?y - block)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty))
                 (not (on ?x ?y)))))
"""
