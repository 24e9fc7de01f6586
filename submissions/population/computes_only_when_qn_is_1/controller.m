function [F, M, trpy, drpy] = controller(qd, t, qn, params)
% CONTROLLER quadrotor controller
% The current states are:
% qd{qn}.pos, qd{qn}.vel, qd{qn}.euler = [roll;pitch;yaw], qd{qn}.omega
% The desired states are:
% qd{qn}.pos_des, qd{qn}.vel_des, qd{qn}.acc_des, qd{qn}.yaw_des, qd{qn}.yawdot_des

persistent Kp Kd KpR KdR
if isempty(Kp)
    Kp  = [7.5; 7.5; 10];
    Kd  = [4.5; 4.5; 6];
    KpR = [190; 190; 65];
    KdR = [19; 19; 11];
end

% =================== Your code goes here ===================
if qn == 1
    st = qd{qn};

    acc_c = st.acc_des + Kd.*(st.vel_des - st.vel) + Kp.*(st.pos_des - st.pos);

    psi_des = st.yaw_des;
    phi_des = (acc_c(1)*sin(psi_des) - acc_c(2)*cos(psi_des))/params.grav;
    theta_des = (acc_c(1)*cos(psi_des) + acc_c(2)*sin(psi_des))/params.grav;

    F = params.mass*(params.grav + acc_c(3));

    eR = [phi_des; theta_des; psi_des] - st.euler;
    eR(3) = atan2(sin(eR(3)), cos(eR(3)));
    eW = [0; 0; st.yawdot_des] - st.omega;
    M = params.I*(KpR.*eR + KdR.*eW);

    trpy = [F, phi_des, theta_des, psi_des];
    drpy = [0, 0, 0, 0];
end
% =================== Your code ends here ===================

end
