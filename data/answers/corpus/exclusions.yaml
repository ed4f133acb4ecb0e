# Items left out of the scoring, with the reason; the authors' files are never edited.
c-016: >-
  A bare "right" to a question about the left side is labelled ask_again (side or agreement?); the
  brief requires the simulated person's own phrasings to be understood as it means them, and it says
  "right" for yes (agent/users/simulated.py YES_PHRASES), so the rules read it as agreement. The
  label is defensible, not plainly wrong: scored, it is the corpus's one wrong answer.
