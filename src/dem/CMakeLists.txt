# dem: the discrete element model. Particles as a struct of arrays, their species and
# first arrangement, the container, the Verlet neighbour list and the DemModel that steps
# them against each other and against the plate interface. Contact laws are in contact/.
target_sources(graindamp_dem PRIVATE
  container.cc
  dem.cc
  neighbour_list.cc
  particle_arrangement.cc
  particle_parameters.cc)
add_subdirectory(contact)
