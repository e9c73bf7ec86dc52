# Short programs a user would copy from; each is also run by CTest.
foreach(example compose_rotations readme camera_path integrate_angular_velocity average_imu euler_conventions
        reorthonormalize imu_attitude_filter)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE hamilton::hamilton)
  add_test(NAME example.${example} COMMAND example_${example})
endforeach()
# Rotation averaging on hamilton::UnitQuaternionManifold, when Ceres is found.
if(HAMILTON_CERES_FOUND)
  add_executable(example_rotation_averaging rotation_averaging.cpp)
  target_link_libraries(example_rotation_averaging PRIVATE hamilton::hamilton hamilton_ceres)
  add_test(NAME example.rotation_averaging COMMAND example_rotation_averaging)
  # docs/ceres.md's cost functor and problem (the page's code is checked against this file
  # by tests/CMakeLists.txt's example_ceres_page_matches).
  add_executable(example_ceres_pose ceres_pose.cpp)
  target_link_libraries(example_ceres_pose PRIVATE hamilton::hamilton hamilton_ceres)
  add_test(NAME example.ceres_pose COMMAND example_ceres_pose)
  # Pose graphs on hamilton::TransformManifold and hamilton::Transform2DManifold.
  foreach(example pose_graph_se3 pose_graph_se2)
    add_executable(example_${example} ${example}.cpp)
    target_link_libraries(example_${example} PRIVATE hamilton::hamilton hamilton_ceres)
    add_test(NAME example.${example} COMMAND example_${example})
  endforeach()
endif()
