crouch: true
captured_above_tilt_deg: -70
head_delay_s: 0.4
