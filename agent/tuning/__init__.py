"""The speech engines' tuning rules: thresholds chosen on the tuning part of the corpora only.

Why in the package and not in the scripts: the rules decide shipped settings, so the tests import
them as any other module (their costs are tested); ``bench/tune_vosk.py`` and
``bench/tune_second_opinion.py`` are only their command lines. Above ``speech`` because a clip is
judged by what the dialogue understands of it (:func:`agent.disambiguation.intents.understand`).
"""
