"""Records: how results reach the disk (atomic writes) and which code made them (the commit).

Imports nothing from hybridnav: the lowest wing.
"""
