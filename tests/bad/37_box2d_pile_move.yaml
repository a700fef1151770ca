# expect 2: piles.0.speed: moves the pile 0.005 m a step, which is not allowed | 2 x solver.length_unit, Box2D's largest move per step
solver: {method: box2d, time_step: 1.0e-3}
piles:
  - {name: a, speed: 5}
