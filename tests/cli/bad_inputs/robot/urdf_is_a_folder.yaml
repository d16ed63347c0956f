name: r
urdf: .
