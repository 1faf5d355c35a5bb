add_library(sepdyn
  common/error.cpp
  model/motion_profile.cpp
  model/model.cpp
  model/paper_biped.cpp
  dynamics/data.cpp
  dynamics/kinematics.cpp
  dynamics/dynamics.cpp
  contact/contact.cpp
  contact/constrained_dynamics.cpp
  contact/schur_solve.cpp
  control/controller.cpp
  sim/system.cpp
  sim/integrator.cpp
  sim/cvode_integrator.cpp
  sim/arkode_integrator.cpp
  sim/rk4_integrator.cpp
  sim/trajectory.cpp
  sim/simulate.cpp
  sim/paper_cases.cpp
  io/csv.cpp
)
target_include_directories(sepdyn PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(sepdyn
  PUBLIC Eigen3::Eigen
  PRIVATE sepdyn_options SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunnonlinsolfixedpoint_shared)
