"""bump_loads_and_sizing: failures found by the random draws, kept as examples."""

#: damper exponent close to 1: the regularisation velocity (2 c dt/mu)^(1/(1-n)) overflowed
#: (local loop, seed 314, draw 16)
EXAMPLES = [
    {"damper.exponent_n": 0.9996817337966903},
]
