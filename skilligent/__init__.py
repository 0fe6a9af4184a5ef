"""The application floor: pipeline, agent, evaluation and CLI on top of the four stage packages."""
__version__ = "0.1.0"
