"""Analysis: LEFM, Tada, energetic size-effect model, elastic fits, beam theory."""
