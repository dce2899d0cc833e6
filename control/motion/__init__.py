"""Motion under the time-triggered controller: the 1-D model, joint control, loop, monitor."""
