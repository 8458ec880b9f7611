add_library(safemotion_frontend
  errors.cpp
  input_file.cpp
  urdf_loader.cpp
  urdf_validation.cpp
  xml_shape.cpp
  inertia_check.cpp
  added_frames.cpp
  chain_builder.cpp
  model.cpp
  mirror_pairs.cpp
  mirror_signs.cpp
  name_suggestions.cpp
)
target_include_directories(safemotion_frontend PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(safemotion_frontend PUBLIC urdfdom::urdfdom_model console_bridge::console_bridge)
