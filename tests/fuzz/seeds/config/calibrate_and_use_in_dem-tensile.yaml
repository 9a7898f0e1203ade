scene: tensile
material: pa6
