# Short programs a user would copy from; each is also run by CTest.
foreach(example compose_rotations readme camera_path integrate_angular_velocity average_imu euler_conventions
        reorthonormalize)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE hamilton::hamilton)
  add_test(NAME example.${example} COMMAND example_${example})
endforeach()
