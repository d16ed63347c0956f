name: r
urdf: [unclosed
