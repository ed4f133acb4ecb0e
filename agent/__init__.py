"""The clarify-bt runtime: one asyncio event loop, dialogue, question generation, CLI."""
