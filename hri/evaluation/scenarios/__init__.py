"""The safety scenario suite: people, perception model, task, violation oracle and the runner.

Pipeline place: around the human-aware controller (`control.safety.human_aware`) in MuJoCo —
`people` (ground truth) → `perception_model` (what the controller sees) → controller → plant →
`oracle` (judged from contacts and ground truth); `suite` runs scenarios × rules, `evaluate`
is `hri eval safety`.
"""
