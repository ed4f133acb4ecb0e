"""One module per subcommand, each with ``register(subparsers)``; the parser calls ``args.handler(args)``.

A handler returns the exit status (0 success) or raises a :class:`core.errors.ClarifyError` (its kind decides the exit status).
"""

COMMAND_MODULES = (
    "demo",
    "learn",
    "export",
    "run",
    "record_demos",
    "say",
    "transcribe",
    "fetch_model",
    "train_relations",
    "bench",
    "ros",
)
