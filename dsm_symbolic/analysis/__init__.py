"""What is derived about a loop: describing functions of its switching element
(:mod:`.describing`), harmonic balance in every form, symbolic, per kind, with a delay and
numeric, with Loeb's test of each solution (:mod:`.hb`), Routh-Hurwitz stability of the linear
part and of the sliding motion (:mod:`.stability`), exact periodic orbits and simulation
(:mod:`.orbits`), and a model file's loop analysed whole for ``dsm analyze`` (:mod:`.analyze`).
"""
