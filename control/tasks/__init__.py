"""The arm's work: reach tasks, the pick-and-place cycle and plan execution."""
