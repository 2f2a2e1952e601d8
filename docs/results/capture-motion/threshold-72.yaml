crouch: true
captured_above_tilt_deg: -72
