# sessions/: filled in by the sessions work (issue 3).
