//! The items of the mechanics: `frame`, `point`, `body`, `spring`, `damper`, `force`
//! and `torque`.

use quote::ToTokens;
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::spanned::Spanned;
use syn::{bracketed, parenthesized, token, Error, Expr, Ident, Result, Token};

use super::free_frame::{free_motion, NameList};
use super::parts::{IndexedName, Vec3Def};
use super::syntax::{
    end_braced_item, end_item, end_of_group, expect, field, fields_group, parse_fields, three,
};
use crate::kw;

/// `frame body in ground { at: [0, 0, zs], rotate: [x(phi), y(theta)] }` or
/// `frame vehicle in ground { planar: [x, y, psi], speeds: [vx, vy, r] }` or
/// `frame chassis in ground { free: [x, y, z, roll, pitch, yaw], speeds: [u, v, w, p, q, r] }`.
pub(crate) struct FrameDef {
    pub name: IndexedName,
    pub parent: IndexedName,
    pub motion: FrameMotionDef,
}

/// How a frame moves relative to its parent.
pub(crate) enum FrameMotionDef {
    /// `at` (default: the parent's origin) and `rotate` (default: no rotation).
    Relative {
        at: Option<Vec3Def>,
        rotate: Vec<RotationDef>,
    },
    Planar {
        coords: [Ident; 3],
        speeds: [Ident; 3],
    },
    /// `free: [x, y, z, roll, pitch, yaw], speeds: [u, v, w, p, q, r]`.
    Free {
        coords: [Ident; 6],
        speeds: [Ident; 6],
    },
}

impl Parse for FrameDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::frame>()?;
        let name: IndexedName = input.parse()?;
        expect::<Token![in]>(
            input,
            "give the parent frame: `frame body in ground { ... }`",
        )?;
        let parent = input.parse()?;
        let content = fields_group(input, "frame")?;
        let (mut at, mut rotate, mut planar, mut speeds) = (None, None, None, None);
        let mut free = None;
        parse_fields(
            &content,
            "frame",
            "`at`, `rotate`, `planar`, `free` or `speeds`",
            |input| {
                if let Some(key) = input.parse::<Option<kw::at>>()? {
                    field(input, key, &mut at, Vec3Def::parse)
                } else if let Some(key) = input.parse::<Option<kw::rotate>>()? {
                    field(input, key, &mut rotate, parse_rotations)
                } else if let Some(key) = input.parse::<Option<kw::planar>>()? {
                    field(input, key, &mut planar, parse_three_idents)
                } else if let Some(key) = input.parse::<Option<kw::free>>()? {
                    field(input, key, &mut free, NameList::parse)
                } else if let Some(key) = input.parse::<Option<kw::speeds>>()? {
                    field(input, key, &mut speeds, NameList::parse)
                } else {
                    Ok(false)
                }
            },
        )?;
        end_braced_item(input)?;
        if let Some(coords) = free {
            let motion = free_motion(
                &name.ident,
                coords,
                speeds,
                &[at.is_some(), rotate.is_some(), planar.is_some()],
            )?;
            return Ok(FrameDef {
                name,
                parent,
                motion,
            });
        }
        let speeds = speeds.map(NameList::three).transpose()?;
        let motion = match (planar, speeds) {
            (None, None) => FrameMotionDef::Relative {
                at,
                rotate: rotate.unwrap_or_default(),
            },
            (Some(coords), Some(speeds)) if at.is_none() && rotate.is_none() => {
                FrameMotionDef::Planar { coords, speeds }
            }
            (Some(_), Some(_)) => {
                return Err(Error::new(
                    name.ident.span(),
                    "a planar frame moves by its `planar` coordinates; remove `at` and `rotate`",
                ))
            }
            _ => return Err(Error::new(
                name.ident.span(),
                "a planar frame needs both `planar: [x, y, yaw]` and `speeds: [vx, vy, yaw_rate]`",
            )),
        };
        Ok(FrameDef {
            name,
            parent,
            motion,
        })
    }
}

/// `x(phi)`: a rotation about an axis of the frame.
pub(crate) struct RotationDef {
    pub axis: model_dsl::ir::Axis,
    pub angle: Expr,
}

impl Parse for RotationDef {
    fn parse(input: ParseStream) -> Result<Self> {
        const HINT: &str = "write a rotation as `x(angle)`, `y(angle)` or `z(angle)`";
        let axis = if input.parse::<Option<kw::x>>()?.is_some() {
            model_dsl::ir::Axis::X
        } else if input.parse::<Option<kw::y>>()?.is_some() {
            model_dsl::ir::Axis::Y
        } else if input.parse::<Option<kw::z>>()?.is_some() {
            model_dsl::ir::Axis::Z
        } else {
            return Err(input.error(HINT));
        };
        if !input.peek(token::Paren) {
            return Err(input.error(HINT));
        }
        let content;
        parenthesized!(content in input);
        let angle = content.parse()?;
        end_of_group(&content, HINT)?;
        Ok(RotationDef { axis, angle })
    }
}

/// `[x(phi), y(theta)]`
fn parse_rotations(input: ParseStream) -> Result<Vec<RotationDef>> {
    if !input.peek(token::Bracket) {
        return Err(input.error("list the rotations in order: `[x(phi), y(theta)]`"));
    }
    let content;
    bracketed!(content in input);
    let rotations = Punctuated::<RotationDef, Token![,]>::parse_terminated(&content)?;
    Ok(rotations.into_iter().collect())
}

/// `[a, b, c]` of plain names.
fn parse_three_idents(input: ParseStream) -> Result<[Ident; 3]> {
    if !input.peek(token::Bracket) {
        return Err(input.error("list three names: `[x, y, psi]`"));
    }
    let content;
    let bracket = bracketed!(content in input);
    three(
        bracket.span.join(),
        Punctuated::<Ident, Token![,]>::parse_terminated(&content)?,
    )
}

/// `point top[corner] in body at [x[corner], y[corner], 0];`
pub(crate) struct PointDef {
    pub name: IndexedName,
    pub frame: IndexedName,
    pub at: Vec3Def,
}

impl Parse for PointDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::point>()?;
        let name = input.parse()?;
        expect::<Token![in]>(
            input,
            "give the point's frame: `point top in body at [x, y, z];`",
        )?;
        let frame = input.parse()?;
        expect::<kw::at>(input, "give the point's position: `at [x, y, z]`")?;
        let at = input.parse()?;
        end_item(input, "point")?;
        Ok(PointDef { name, frame, at })
    }
}

/// `body sprung in body { mass: ms, at: [0, 0, 0], inertia: [ixx, iyy, izz] }`
pub(crate) struct BodyDef {
    pub name: IndexedName,
    pub frame: IndexedName,
    pub mass: Expr,
    /// Mass centre (default: the frame's origin).
    pub at: Option<Vec3Def>,
    pub inertia: Option<InertiaDef>,
}

impl Parse for BodyDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::body>()?;
        let name: IndexedName = input.parse()?;
        expect::<Token![in]>(
            input,
            "give the body's frame: `body sprung in body { mass: ms }`",
        )?;
        let frame = input.parse()?;
        let content = fields_group(input, "body")?;
        let (mut mass, mut at, mut inertia) = (None, None, None);
        parse_fields(&content, "body", "`mass`, `at` or `inertia`", |input| {
            if let Some(key) = input.parse::<Option<kw::mass>>()? {
                field(input, key, &mut mass, Expr::parse)
            } else if let Some(key) = input.parse::<Option<kw::at>>()? {
                field(input, key, &mut at, Vec3Def::parse)
            } else if let Some(key) = input.parse::<Option<kw::inertia>>()? {
                field(input, key, &mut inertia, InertiaDef::parse)
            } else {
                Ok(false)
            }
        })?;
        end_braced_item(input)?;
        let mass = mass.ok_or_else(|| {
            Error::new(
                name.ident.span(),
                "give the body a mass: `{ mass: m, ... }`",
            )
        })?;
        Ok(BodyDef {
            name,
            frame,
            mass,
            at,
            inertia,
        })
    }
}

/// `[ixx, iyy, izz]` (principal axes along the frame's) or three rows `[[..], [..], [..]]`.
pub(crate) enum InertiaDef {
    Diagonal(Vec3Def),
    Full([Vec3Def; 3]),
}

impl Parse for InertiaDef {
    fn parse(input: ParseStream) -> Result<Self> {
        if !input.peek(token::Bracket) {
            return Err(input.error(
                "write the inertia as `[ixx, iyy, izz]` or as three rows `[[ixx, ixy, ixz], [..], [..]]`",
            ));
        }
        let content;
        let bracket = bracketed!(content in input);
        let span = bracket.span.join();
        if content.peek(token::Bracket) {
            let rows = Punctuated::<Vec3Def, Token![,]>::parse_terminated(&content)?;
            Ok(InertiaDef::Full(three(span, rows)?))
        } else {
            Ok(InertiaDef::Diagonal(Vec3Def::in_brackets(span, &content)?))
        }
    }
}

/// `spring name { k: .., stretch: .. }`, `damper name { c: .., stretch: .. }`, or either
/// with `force: ..` (a law of `stretch` and `stretch_rate`) instead of `k` or `c`.
pub(crate) struct ElementDef {
    pub name: IndexedName,
    pub stretch: Expr,
    pub law: LawDef,
}

/// The law of an element.
pub(crate) enum LawDef {
    Stiffness(Expr),
    Damping(Expr),
    Force(Expr),
}

impl Parse for ElementDef {
    fn parse(input: ParseStream) -> Result<Self> {
        let is_spring = input.parse::<Option<kw::spring>>()?.is_some();
        if !is_spring {
            input.parse::<kw::damper>()?;
        }
        let item = if is_spring { "spring" } else { "damper" };
        let name: IndexedName = input.parse()?;
        let content = fields_group(input, item)?;
        let (mut stretch, mut law) = (None, None);
        let laws = if is_spring {
            "`k` or `force`"
        } else {
            "`c` or `force`"
        };
        let expected = format!("`stretch`, {laws}");
        parse_fields(&content, item, &expected, |input| {
            if let Some(key) = input.parse::<Option<kw::stretch>>()? {
                field(input, key, &mut stretch, Expr::parse)
            } else if is_spring && input.peek(kw::k) {
                let key = input.parse::<kw::k>()?;
                law_field(input, key, &mut law, laws, LawDef::Stiffness)
            } else if !is_spring && input.peek(kw::c) {
                let key = input.parse::<kw::c>()?;
                law_field(input, key, &mut law, laws, LawDef::Damping)
            } else if let Some(key) = input.parse::<Option<kw::force>>()? {
                law_field(input, key, &mut law, laws, LawDef::Force)
            } else {
                Ok(false)
            }
        })?;
        end_braced_item(input)?;
        let span = name.ident.span();
        let stretch = stretch.ok_or_else(|| {
            Error::new(
                span,
                format!("give the {item} its stretch: `stretch: pos_z(top) - zu`"),
            )
        })?;
        let law = law.ok_or_else(|| Error::new(span, format!("give the {item} a law: {laws}")))?;
        Ok(ElementDef { name, stretch, law })
    }
}

/// The law field `key: value` of an element, which has one law.
fn law_field<K: ToTokens>(
    input: ParseStream,
    key: K,
    law: &mut Option<LawDef>,
    laws: &str,
    make: fn(Expr) -> LawDef,
) -> Result<bool> {
    if law.is_some() {
        return Err(Error::new(
            key.span(),
            format!("an element has one law, {laws}; remove one of them"),
        ));
    }
    field(input, key, law, |input| input.parse().map(make))
}

/// `force tire at contact in wheel = [fx, fy, 0];` or `torque drive on hub in hub = [..];`
pub(crate) struct LoadDef {
    pub name: IndexedName,
    pub target: LoadTargetDef,
    /// The frame the components are given in.
    pub frame: IndexedName,
    pub vector: Vec3Def,
}

/// What a load acts on.
pub(crate) enum LoadTargetDef {
    /// A force at a point.
    Point(IndexedName),
    /// A torque on the bodies of a frame.
    Frame(IndexedName),
}

impl Parse for LoadDef {
    fn parse(input: ParseStream) -> Result<Self> {
        let is_force = input.parse::<Option<kw::force>>()?.is_some();
        if !is_force {
            input.parse::<kw::torque>()?;
        }
        let name = input.parse()?;
        let target = if is_force {
            expect::<kw::at>(
                input,
                "give the point the force acts at: `force f at contact in wheel = [fx, fy, fz];`",
            )?;
            LoadTargetDef::Point(input.parse()?)
        } else {
            expect::<kw::on>(
                input,
                "give the frame the torque acts on: `torque t on hub in hub = [mx, my, mz];`",
            )?;
            LoadTargetDef::Frame(input.parse()?)
        };
        expect::<Token![in]>(
            input,
            "give the frame of the components: `in wheel = [x, y, z]`",
        )?;
        let frame = input.parse()?;
        expect::<Token![=]>(input, "give the components: `= [x, y, z]`")?;
        let vector = input.parse()?;
        end_item(input, if is_force { "force" } else { "torque" })?;
        Ok(LoadDef {
            name,
            target,
            frame,
            vector,
        })
    }
}
