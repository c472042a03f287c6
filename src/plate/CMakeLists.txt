# plate: the plate interface (all the DEM and the coupler know of a plate), the physical
# plate description, the registry of plate backends, and the `rigid` floor backend.
target_sources(graindamp_plate PRIVATE
  accuracy_models.cc
  plate_description.cc
  located_points.cc
  flat_surface_plate.cc
  plate_model.cc
  plate_registry.cc
  rigid_floor.cc)
