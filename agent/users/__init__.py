"""Who answers the robot's questions, all behind :class:`agent.disambiguation.channel.UserChannel`.

==============  ==============================================================================
``simulated``   a simulated person who answers from the scene's ``intended`` marks (in text)
``person``      a simulated person with their own view (``person_view``) and people's words
                (``answer_corpus``), who may hesitate or err near a relation's boundary
``voice``       speech: the simulated person through TTS → WAV → STT, and the microphone with
                the speaker
``keyboard``    the keyboard (the headless fallback)
``replay``      answers replayed from a file, typed or WAV
``decoding``    what the decoding channels share: the turn's grammar, who decided
``factory``     builds the channel a run talks to from :class:`UserSettings` (one place)
==============  ==============================================================================
"""

from agent.users.factory import USER_KINDS, UserSettings, assumed_error_rate, channel_factory

__all__ = ["USER_KINDS", "UserSettings", "assumed_error_rate", "channel_factory"]
