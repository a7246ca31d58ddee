<!-- expect: 1: the file has no element: not a URDF file -->
