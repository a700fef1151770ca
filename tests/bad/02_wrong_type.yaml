# expect 2: 02_wrong_type.yaml:3:12: material.density: 'heavy' is not allowed (a finite number)
material:
  density: heavy
