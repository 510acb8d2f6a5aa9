# Unit tests, one folder per room of src/ (label: the room's name).
foreach(room numerics model kinematics capacity analysis faults workspace control io design cli)
  add_subdirectory(${room})
endforeach()
