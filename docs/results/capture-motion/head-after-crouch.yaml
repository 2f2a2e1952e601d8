head_delay_s: 0.4
