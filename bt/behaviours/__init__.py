"""py_trees behaviours of the learned tree, bound to a robot and a frame registry.

Lifecycle (py_trees): configuration in ``__init__`` only, long work started in ``initialise`` as an
asyncio task, ``update`` only polls (a tick is pure logic), ``terminate`` cancels what still runs.
"""
