name: r
urdf: no_such_robot.urdf
