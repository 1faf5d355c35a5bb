add_executable(sepdyn_cli main.cpp)
set_target_properties(sepdyn_cli PROPERTIES OUTPUT_NAME sepdyn)
target_link_libraries(sepdyn_cli PRIVATE sepdyn sepdyn_options CLI11::CLI11)
