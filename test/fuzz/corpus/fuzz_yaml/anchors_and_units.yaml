# Hand-made seed: anchors, aliases, flow maps and quantities with units.
defaults: &soil {density: 2600 kg/m^3, youngs_modulus: 5 MPa, poisson_ratio: 0.3}
materials:
  - {name: soil, <<: *soil}
  - name: steel
    density: 7.85 g/cm^3
    shear_modulus: 79 GPa
    poisson_ratio: 0.3
pairs:
  - {materials: [soil, soil], model: eepa, restitution: 0.5, static_friction: 0.6,
     rolling_friction: 0.3, plasticity_ratio: 0.5, surface_energy: 1 J/m^2}
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
duration: 0.3 s
list: [1 mm, 2 mm, "3 mm"]
