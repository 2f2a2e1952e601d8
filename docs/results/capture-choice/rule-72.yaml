captured_above_tilt_deg: -72
