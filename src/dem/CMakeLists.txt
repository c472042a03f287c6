# dem: the discrete element model. Particles as a struct of arrays, their species and
# first arrangement, the container, the Verlet neighbour list and the DemModel that steps
# them against each other and against the plate interface: its parts are the pair
# contacts, the boundary contacts found on the floor and under the lid (floor_contacts,
# which reads the plate's surface patches and loads it) and at the walls, and the energy
# accounts. Contact laws are in contact/.
target_sources(graindamp_dem PRIVATE
  boundary_contacts.cc
  container.cc
  dem.cc
  dem_energy_accounts.cc
  floor_contacts.cc
  neighbour_list.cc
  pair_contacts.cc
  particle_arrangement.cc
  particle_parameters.cc
  size_distribution.cc
  wall_contacts.cc)
add_subdirectory(contact)
