crouch: true
