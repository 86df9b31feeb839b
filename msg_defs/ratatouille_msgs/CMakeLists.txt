cmake_minimum_required(VERSION 3.16)
project(ratatouille_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development NumPy)

# The PyPI wheels export their *__rosidl_generator_py targets with include paths of the
# machine that built them; point them at this Python's and NumPy's headers instead.
foreach(dep std_msgs geometry_msgs builtin_interfaces)
  if(TARGET ${dep}::${dep}__rosidl_generator_py)
    set_target_properties(${dep}::${dep}__rosidl_generator_py PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${Python3_INCLUDE_DIRS};${Python3_NumPy_INCLUDE_DIRS}")
  endif()
endforeach()

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/PersonDetection.msg"
  "msg/PersonDetectionArray.msg"
  "msg/TrackedHuman.msg"
  "msg/TrackedHumanArray.msg"
  "msg/PolicyState.msg"
  "msg/ActionChunk.msg"
  "msg/MuxStatus.msg"
  "msg/ShieldStatus.msg"
  DEPENDENCIES std_msgs geometry_msgs builtin_interfaces
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
