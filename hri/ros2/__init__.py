"""ROS 2 on zenoh without ROS: rmw_zenoh's keys and liveliness tokens, CDR, REP-2011 type hashes.

Everything here is pure except `participant` (one zenoh session that joins a ROS 2 graph); the
bridge node that uses it is `hri.pipeline.nodes.ros2`.
"""
