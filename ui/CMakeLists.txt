# ui/: filled in by the console work (issue 5).
