"""The numbers of van Wachem et al. (2001) that the reports compare with (Table 2, section 5,
Figs. 4 and 7; /work/shared/notes/paper.md), in one place.

Table 2 at U = 1.0 m/s prints the standard deviations 0.332, 0.180 and 0.298 m for A, B and C,
ten times every other entry: read here as 0.032, 0.018 and 0.029 m; PRINTED_1_0 keeps what is
printed.
"""
STRATEGIES = ("A", "B", "C")
VELOCITIES = (0.8, 0.9, 1.0)

# bed expansion [m], mean and standard deviation, per strategy (and the experiment) and U [m/s]
TABLE_2 = {
    ("A", 0.8): (0.119, 0.021), ("A", 0.9): (0.124, 0.027), ("A", 1.0): (0.146, 0.032),
    ("B", 0.8): (0.094, 0.003), ("B", 0.9): (0.097, 0.008), ("B", 1.0): (0.104, 0.018),
    ("C", 0.8): (0.162, 0.041), ("C", 0.9): (0.190, 0.046), ("C", 1.0): (0.212, 0.029),
    ("experiment", 0.8): (0.114, 0.009), ("experiment", 0.9): (0.120, 0.019),
    ("experiment", 1.0): (0.138, 0.019),
}
PRINTED_1_0 = {"A": 0.332, "B": 0.180, "C": 0.298}
# section 5: time-averaged pressure drop at U = 0.9 m/s [Pa]; none given at 0.8 or 1.0 m/s
PRESSURE_DROP_0_9 = {"experiment": 480.0, "A": 340.0, "B": 300.0, "C": 483.0}
# section 5 on Fig. 7: "the dominant frequency at approximately 3 Hz ... similar in the experiment
# and in all the simulations", with broader peaks in the simulations
FREQUENCY = 3.0
# section 5 on Fig. 4: rotational energy "an order of magnitude smaller" than the translational
ROTATIONAL_RATIO = 0.1
# minimum fluidization [m/s]: measured, and from Ergun's equation
UMF_MEASURED = 0.72
UMF_ERGUN = 0.74
# Table 1: the particle counts of the strategies
PARTICLES = {"A": 3110, "B": 3110, "C": 4080}
