crouch: false
