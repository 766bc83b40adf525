# [leodrift, issue #16] Offline tuning of planner parameters by running the closed loop (above sim).
sk_module(tuning DEPS sk_sim sk_optim)
