"""The errors of the user channels, in :mod:`core.errors`' tree (a bad channel is bad input: exit 2)."""

from __future__ import annotations

from core.errors import BadInputError


class ChannelSetupError(BadInputError, ValueError):
    """A channel cannot be built from what the user gave (an answers file, a device, a voice)."""
