"""Who produced an executed command: the codes stored in datasets and bags.

The dataset's ``source`` column, the simulator's mix driver, the expert joystick and bag
extraction all use these (a torch-free module, so none of them loads torch for two numbers).
"""

#: The autonomous source (the path-tracking MPC while collecting).
SOURCE_MPC = 0
#: The human expert (the joystick override), or the simulated expert.
SOURCE_EXPERT = 1
