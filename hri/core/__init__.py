"""The ground layer: messages, errors, statistics and the COCO-18 topology.

Everything else imports downward from here; this package imports nothing from the project.
"""
