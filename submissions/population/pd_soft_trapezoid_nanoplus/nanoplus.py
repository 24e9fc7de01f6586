def nanoplus():
    """Vehicle constants from the handout (section 3) and the controller gains."""
    gains = dict(kp_xy=3.5, kd_xy=3.0,      # soft on purpose: never saturates
                 kp_z=6.0, kd_z=4.0,
                 kp_rp=100.0, kd_rp=10.0,
                 kp_yaw=25.0, kd_yaw=6.0)
    vehicle = dict(mass=0.176, grav=9.81, arm_length=0.085)
    vehicle.update(gains)
    return vehicle
