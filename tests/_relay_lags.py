r"""A relay on ``K/(s(T_1 s + 1)(T_2 s + 1))`` (``T_2``'s example left to the test, ``%s`` in the
head), with a frequency and an amplitude symbol of the test's names: the fixture of the tests
of quantities decided at the paper's example values."""


def head(frequency, amplitude):
    """The claims file's head with ``frequency`` and ``amplitude`` declared: ``(name, latex)``."""
    return (r"""
[symbols]
K = { assume = "positive", example = "2" }
T_1 = { assume = "positive", latex = 'T_1', example = "1" }
T_2 = { assume = "positive", latex = 'T_2'%s }
M = { assume = "positive", example = "1" }
""" + "".join(f"{n} = {{ assume = \"positive\", latex = '{t}' }}\n" for n, t in (frequency, amplitude)) + r"""
[models.m]
loop = { transfer_function = '\frac{K}{s(T_1 s + 1)(T_2 s + 1)}' }
nonlinearity = { kind = "relay", amplitude = "M" }
""")
