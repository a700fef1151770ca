# expect 2: 02_wrong_type.yaml:3:12: material.density: expected a finite number, found 'heavy'
material:
  density: heavy
