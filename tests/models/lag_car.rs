// First-order `state`s, declared once for the generated-code tests (states, C source)
// and the compile-pass suite: a first-order lag of an input, and a cart whose damper
// acts through a lag of the cart's velocity (read with `vel_x`), the form of a tire's
// relaxation length; and numbers with units.

vehicle::model! {
    /// A cart on a spring with a lagged damper, and a first-order lag of an input.
    pub LagCar {
        param m: kg = 100.0;
        param k: N/m = 4000.0;
        param c: N*s/m = 300.0;
        /// Time constant of the lagged damper.
        param tau: s = 0.05;
        /// Time constant of the lag of the input.
        param tau_y: s = 0.2;
        /// What the lag follows.
        input target: m;
        coord x: m;
        frame cart_frame in ground { at: [x, 0, 0] }
        point nose in cart_frame at [0, 0, 0];
        body cart in cart_frame { mass: m }
        spring anchor { k: k, stretch: x }
        /// The cart's velocity, lagged.
        state v_lag: m/s, rate: (vel_x(nose, ground) - v_lag) / tau;
        /// A first-order lag of `target`.
        state y: m, rate: (target - y) / tau_y;
        force lagged_damper at nose in ground = [-c * v_lag, 0, 0];
        /// A constant push, written as a number with its unit.
        force preload at nose in ground = [20.0 [N], 0, 0];
        output y_rate = der(y);
        output damper_force = -c * v_lag;
        output preload_accel = 20.0 [N] / m;
    }
}
