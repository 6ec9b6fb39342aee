"""The ``dsm`` commands, one module each: ``register(subparsers)`` adds the command's options
and ``run(args)`` runs it, importing what it needs only then (so ``dsm --help`` stays cheap);
:mod:`.proofs`, :mod:`.check`, :mod:`.lint`, :mod:`.init`, :mod:`.explain`, :mod:`.prove`, the
numeric commands on a model file (:mod:`.hb` and :mod:`.cycle`, with :mod:`._model`;
:mod:`.simulate`; :mod:`._output` prints their JSON or text) and the outputs (:mod:`.latex`,
:mod:`.figures`, :mod:`.report`, :mod:`.coq`, :mod:`.table`).
"""
