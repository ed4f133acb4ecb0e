"""Behavior Trees: py_trees behaviours, learning from demonstration, tree files and rendering."""
