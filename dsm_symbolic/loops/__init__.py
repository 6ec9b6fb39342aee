"""Models and loops: the library's symbols with their assumptions (:mod:`.symbols`) and the
sliding-mode loop composed from its parts (:mod:`.models`: plant, actuator, sliding manifold,
reaching law), with its state-space matrices, transfer functions and numeric arrays, so that
the symbolic and the numeric layers describe one system.
"""
