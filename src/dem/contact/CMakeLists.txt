# dem/contact: contact laws, composed at run time of a normal force, a normal damping and
# a tangential force, each a small class registered by name (contact_parts.h). Adding a
# model is adding its file here and a line below.
target_sources(graindamp_dem PRIVATE
  contact_law.cc
  contact_model.cc
  resistance_coefficients.cc
  rolling_resistance.cc
  twisting_resistance.cc
  pair_properties.cc
  hertz_normal_force.cc
  mindlin_tangential_force.cc
  restitution.cc
  tsuji_damping.cc)
