crouch: false
captured_above_tilt_deg: -70
