"""Stereo depth in the loop: a rectified pair → SGBM disparity → world points (`DepthCloud`)."""
