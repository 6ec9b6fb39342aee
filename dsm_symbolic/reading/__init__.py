"""What is read from files: a paper's LaTeX (:mod:`.latex`), model files of a loop in TOML
(:mod:`.modelfile`), claims files beside a paper (:mod:`.claimsfile`), and the claims-file drafts
that ``dsm init`` reads out of a paper (:mod:`.draft`).  Everything read from a file is parsed
by an allow-listed grammar into SymPy objects (never by ``eval`` or ``sympify``), and bad input is
a one-line error naming the thing and its value.
"""
