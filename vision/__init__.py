"""Perception: detectors, camera geometry, grasp points and the frame registry (no PyBullet here)."""
