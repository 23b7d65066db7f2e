"""hybridnav core: worlds, simulation, planning, sub-goals, learning. Importable without ROS."""

__version__ = "0.1.0"
