"""The arm: robots as DH tables with limits and link radii, kinematics and capsule geometry."""
