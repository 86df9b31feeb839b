# One person found in the Ouster reflectivity image.
# Box in pixels of the destaggered image (u = column, v = row), score in [0, 1],
# and the person's 3-D position in the sensor frame of the enclosing array's header.
float32 u_min
float32 v_min
float32 u_max
float32 v_max
float32 score
geometry_msgs/Point position
