name: s
 primitive:
  type: sphere
 radius: 0.04
