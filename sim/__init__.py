"""The PyBullet world: YuMi, table objects, RGB-D camera, skills, demonstrator."""
