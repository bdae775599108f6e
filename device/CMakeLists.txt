# device/: filled in by the device work (issue 4).
