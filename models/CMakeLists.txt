# models: the reduced-order models, each integrated with SUNDIALS CVODE.
add_library(vibcon_models
  contact_path.cpp
  cohesion_load.cpp
  cvode_integrator.cpp
  film_flow.cpp
  fin_body.cpp
  fin_grip.cpp
  gentle_throw.cpp
  inelastic_flight.cpp
  layered.cpp
  oblique.cpp
  physical_bounds.cpp
  prediction_json.cpp
  registry.cpp
  single_body.cpp
  steady_state.cpp
  sweep.cpp)
target_link_libraries(vibcon_models PUBLIC vibcon_core
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared OpenMP::OpenMP_CXX)
