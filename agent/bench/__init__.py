"""The bench (``clarify-bt bench``) by job: its tasks and random scenes (:mod:`~agent.bench.scenes`),
the runs (:mod:`~agent.bench.runs`), the verdict and rows (:mod:`~agent.bench.judging`) and the plot
(:mod:`~agent.bench.plots`); :mod:`agent.commands.bench` only parses the command line and wires them.
"""
