"""Training: stage 1 the MVAE (then frozen), the text encoder, stage 2 the three priors.
`python3 -m pamor_train.train --help`."""
