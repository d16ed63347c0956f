# A conical flask-like cone (paper Fig. 9): base at z = -h/2, apex at +h/2, origin at half height.
name: flask
primitive: {type: cone, radius: 0.05, height: 0.14}
mass: 0.25
friction: 0.5
