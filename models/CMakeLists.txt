add_library(vibcon_models cvode_integrator.cpp)
target_link_libraries(vibcon_models PUBLIC vibcon_core PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)
