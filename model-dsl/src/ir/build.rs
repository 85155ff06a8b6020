//! Builder methods, so that tests and tools can declare models in a few lines:
//! `model.param("ms", "kg", 400.0).coord("zs", "m")`.

use super::{
    Axis, Body, Coord, CoordRate, Decl, Element, Expr, Frame, FrameMotion, Gravity, Input, Law,
    Let, Load, LoadKind, Model, Output, Param, Point, Rotation, Speed, Value, Vec3,
};

impl Model {
    /// An empty model called `name`.
    pub fn new(name: &str) -> Model {
        Model {
            name: name.to_owned(),
            ..Model::default()
        }
    }

    pub fn param(&mut self, name: &str, unit: &str, default: f64) -> &mut Model {
        self.params.push(Param {
            decl: Decl::new(name),
            unit: unit.to_owned(),
            default: Value::One(Expr::num(default)),
            range: None,
            choices: Vec::new(),
        });
        self
    }

    /// A parameter whose values must lie in `[min, max]`.
    pub fn ranged_param(
        &mut self,
        name: &str,
        unit: &str,
        default: f64,
        min: f64,
        max: f64,
    ) -> &mut Model {
        self.param(name, unit, default);
        let param = self.params.last_mut().expect("just pushed");
        param.range = Some(super::ParamRange {
            min: Some(Expr::num(min)),
            max: Some(Expr::num(max)),
            span: None,
        });
        self
    }

    /// A choice parameter: its value is the index of one of `choices`.
    pub fn choice_param(&mut self, name: &str, choices: &[&str], default: usize) -> &mut Model {
        self.param(name, "1", default as f64);
        let param = self.params.last_mut().expect("just pushed");
        param.choices = choices.iter().map(|&c| c.to_owned()).collect();
        self
    }

    pub fn input(&mut self, name: &str, unit: &str) -> &mut Model {
        self.inputs.push(Input {
            decl: Decl::new(name),
            unit: unit.to_owned(),
        });
        self
    }

    /// A coordinate with its own speed `{name}_dot`.
    pub fn coord(&mut self, name: &str, unit: &str) -> &mut Model {
        self.coords.push(Coord {
            decl: Decl::new(name),
            unit: unit.to_owned(),
            rate: CoordRate::OwnSpeed,
        });
        self
    }

    /// A coordinate whose rate is an expression of declared speeds.
    pub fn coord_with_rate(&mut self, name: &str, unit: &str, rate: Expr) -> &mut Model {
        self.coords.push(Coord {
            decl: Decl::new(name),
            unit: unit.to_owned(),
            rate: CoordRate::Expr(rate),
        });
        self
    }

    pub fn speed(&mut self, name: &str, unit: &str) -> &mut Model {
        self.speeds.push(Speed {
            decl: Decl::new(name),
            unit: unit.to_owned(),
        });
        self
    }

    /// A frame at `origin` in `parent`, rotated by `rotations` in order.
    pub fn frame(
        &mut self,
        name: &str,
        parent: &str,
        origin: Vec3,
        rotations: Vec<(Axis, Expr)>,
    ) -> &mut Model {
        self.frames.push(Frame {
            decl: Decl::new(name),
            parent: parent.to_owned(),
            motion: FrameMotion::Relative {
                origin,
                rotations: rotations
                    .into_iter()
                    .map(|(axis, angle)| Rotation { axis, angle })
                    .collect(),
            },
        });
        self
    }

    /// A planar frame with coordinates `[x, y, yaw]` and speeds `[vx, vy, yaw_rate]`.
    pub fn planar_frame(
        &mut self,
        name: &str,
        parent: &str,
        coords: [&str; 3],
        speeds: [&str; 3],
    ) -> &mut Model {
        let [x, y, yaw] = coords.map(Decl::new);
        let [vx, vy, yaw_rate] = speeds.map(Decl::new);
        self.frames.push(Frame {
            decl: Decl::new(name),
            parent: parent.to_owned(),
            motion: FrameMotion::Planar {
                x,
                y,
                yaw,
                vx,
                vy,
                yaw_rate,
            },
        });
        self
    }

    pub fn point(&mut self, name: &str, frame: &str, position: Vec3) -> &mut Model {
        self.points.push(Point {
            decl: Decl::new(name),
            frame: frame.to_owned(),
            position,
        });
        self
    }

    /// A body with a diagonal inertia tensor (`None`: a point mass).
    pub fn body(
        &mut self,
        name: &str,
        frame: &str,
        mass: Expr,
        at: Vec3,
        inertia: Option<Vec3>,
    ) -> &mut Model {
        let inertia = inertia.map(|[ixx, iyy, izz]| {
            let zero = || Expr::num(0.0);
            [
                [ixx, zero(), zero()],
                [zero(), iyy, zero()],
                [zero(), zero(), izz],
            ]
        });
        self.bodies.push(Body {
            decl: Decl::new(name),
            frame: frame.to_owned(),
            mass,
            at,
            inertia,
        });
        self
    }

    fn element(&mut self, name: &str, stretch: Expr, law: Law) -> &mut Model {
        self.elements.push(Element {
            decl: Decl::new(name),
            stretch,
            law,
        });
        self
    }

    pub fn spring(&mut self, name: &str, stretch: Expr, stiffness: Expr) -> &mut Model {
        self.element(name, stretch, Law::Stiffness(stiffness))
    }

    pub fn damper(&mut self, name: &str, stretch: Expr, damping: Expr) -> &mut Model {
        self.element(name, stretch, Law::Damping(damping))
    }

    /// An element with any tension law of `stretch` and `stretch_rate`.
    pub fn tension(&mut self, name: &str, stretch: Expr, law: Expr) -> &mut Model {
        self.element(name, stretch, Law::Force(law))
    }

    pub fn force(&mut self, name: &str, point: &str, frame: &str, vector: Vec3) -> &mut Model {
        self.loads.push(Load {
            decl: Decl::new(name),
            kind: LoadKind::Force {
                point: point.to_owned(),
            },
            frame: frame.to_owned(),
            vector,
        });
        self
    }

    pub fn torque(&mut self, name: &str, on: &str, frame: &str, vector: Vec3) -> &mut Model {
        self.loads.push(Load {
            decl: Decl::new(name),
            kind: LoadKind::Torque { on: on.to_owned() },
            frame: frame.to_owned(),
            vector,
        });
        self
    }

    pub fn gravity(&mut self, g: Expr) -> &mut Model {
        self.gravity = Some(Gravity { g, span: None });
        self
    }

    /// `index name in [members]`.
    pub fn index_set(&mut self, name: &str, members: &[&str]) -> &mut Model {
        self.index_sets.push(super::IndexSet {
            name: name.to_owned(),
            members: members.iter().map(|m| (*m).to_owned()).collect(),
            span: None,
        });
        self
    }

    /// `let name[set] = [v1, v2, ...]`: one value per member.
    pub fn let_per_member(&mut self, name: &str, values: Vec<Expr>) -> &mut Model {
        self.lets.push(Let {
            decl: Decl::new(name),
            value: Value::PerMember(values),
        });
        self
    }

    pub fn let_value(&mut self, name: &str, value: Expr) -> &mut Model {
        self.lets.push(Let {
            decl: Decl::new(name),
            value: Value::One(value),
        });
        self
    }

    pub fn output(&mut self, name: &str, value: Expr) -> &mut Model {
        self.outputs.push(Output {
            decl: Decl::new(name),
            value,
        });
        self
    }

    pub fn assume_small(&mut self, name: &str) -> &mut Model {
        self.small.push((name.to_owned(), None));
        self
    }
}
