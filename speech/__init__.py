"""Speech: recognisers, synthesisers, audio sources and sinks."""
