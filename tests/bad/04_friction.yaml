# expect 2: material.friction: -0.2 is not allowed (a number >= 0)
material: {friction: -0.2}
