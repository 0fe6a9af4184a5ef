"""The pybullet tea-service world, its sensors, the scripted teacher and demonstration files."""
