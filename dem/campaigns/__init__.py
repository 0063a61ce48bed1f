"""Run matrices: pure functions that turn a validated config section into the runs a campaign needs."""
