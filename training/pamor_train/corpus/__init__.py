"""The PAMoR motion corpus: Bandai-Namco (retargeted to the G1) and g1-moves, as 20 Hz G1 motion with
action texts, measured valence-arousal labels and a train / held-out split. docs/corpus.md documents
the on-disk format; `python3 -m pamor_train.corpus --help` builds it. Needs numpy (and matplotlib for the
report's picture).
"""
