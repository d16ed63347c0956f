# graspsim grasp taxonomy: for each object primitive, the grasp types the planner tries, in order (paper Table 2).
# Keys: box, sphere, cylinder, cone. Grasp types: pinch, spherical, thumb_supported_pinch, palm_supported_pinch
# (hyphens accepted). A primitive left out has no grasp types. The paper's section 4.2 text gives the cone
# "thumb supported pinch and spherical"; Table 2 gives spherical and palm supported pinch, which this file follows.
box: [pinch, thumb_supported_pinch]
sphere: [spherical, palm_supported_pinch]
cylinder: [pinch, thumb_supported_pinch, spherical, palm_supported_pinch]
cone: [spherical, palm_supported_pinch]
