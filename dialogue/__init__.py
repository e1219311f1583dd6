"""Dialogue: utterance understanding, the dialogue state machine and multimodal fusion (issue 3)."""
