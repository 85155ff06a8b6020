// A torque-free rigid box with a full inertia tensor, declared twice: with a `free`
// frame (body-fixed speeds) and with the existing constructs (origin coordinates and
// Z-Y-X Euler angles whose rates are the speeds). Shared by the generated-code and the
// derivation tests.

vehicle::model! {
    /// A rigid box in 3-D with body-fixed speeds, no forces: the principal axes are not
    /// the frame's (the products of inertia are not zero).
    pub FreeBox {
        param m: kg = 3.0;
        param ixx: kg*m^2 = 0.52;
        param iyy: kg*m^2 = 0.81;
        param izz: kg*m^2 = 1.13;
        param ixy: kg*m^2 = 0.11;
        param ixz: kg*m^2 = 0.06;
        param iyz: kg*m^2 = 0.09;
        frame block in ground {
            free: [x, y, z, roll, pitch, yaw],
            speeds: [u, v, w, p, q, r],
        }
        body box_body in block {
            mass: m,
            inertia: [[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]],
        }
    }
}

vehicle::model! {
    /// The same box with the origin's ground coordinates and Z-Y-X Euler angles as
    /// coordinates and their rates as speeds (Kane and Lagrange both derive it).
    pub EulerBox {
        param m: kg = 3.0;
        param ixx: kg*m^2 = 0.52;
        param iyy: kg*m^2 = 0.81;
        param izz: kg*m^2 = 1.13;
        param ixy: kg*m^2 = 0.11;
        param ixz: kg*m^2 = 0.06;
        param iyz: kg*m^2 = 0.09;
        coord x: m;
        coord y: m;
        coord z: m;
        coord yaw: rad;
        coord pitch: rad;
        coord roll: rad;
        frame block in ground { at: [x, y, z], rotate: [z(yaw), y(pitch), x(roll)] }
        body box_body in block {
            mass: m,
            inertia: [[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]],
        }
    }
}
