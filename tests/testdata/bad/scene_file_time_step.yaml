# A time step of zero.
time_step: 0
