# Items left out of the scoring, with the reason; the authors' files are never edited. None at present.
{}
