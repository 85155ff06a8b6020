//! The grammar of `model!` as `syn` parsers: one type per production, with the spans
//! the lowering needs. Expressions stay `syn::Expr` here; [`crate::expr`] checks that
//! they are in the expression language when lowering, so that all expression errors of
//! a model are reported together.

use proc_macro2::Span;
use quote::ToTokens;
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::spanned::Spanned;
use syn::{
    braced, bracketed, parenthesized, token, Attribute, Error, Expr, Ident, LitInt, Result, Token,
    Visibility,
};

use crate::kw;

/// The item keywords, for error messages.
const ITEM_KEYWORDS: &str = "`index`, `param`, `input`, `coord`, `speed`, `assume`, `frame`, \
    `point`, `body`, `spring`, `damper`, `force`, `torque`, `gravity`, `let`, `fn` or `output`";

/// `#[doc] vis Name { item* }`: the whole input of `model!`.
pub(crate) struct ModelDef {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub ident: Ident,
    pub items: Vec<Item>,
}

impl Parse for ModelDef {
    fn parse(input: ParseStream) -> Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis = input.parse()?;
        let ident = expect(input, "name the model: `pub QuarterCar { ... }`")?;
        if !input.peek(token::Brace) {
            return Err(input.error("declare the model's items in braces: `QuarterCar { ... }`"));
        }
        let content;
        braced!(content in input);
        let mut items = Vec::new();
        while !content.is_empty() {
            items.push(content.parse()?);
        }
        if !input.is_empty() {
            return Err(input.error("`model!` declares one model; remove what follows its braces"));
        }
        Ok(ModelDef {
            attrs,
            vis,
            ident,
            items,
        })
    }
}

/// An item with its doc comments.
pub(crate) struct Item {
    /// The `///` lines, one leading space removed from each, joined by newlines.
    pub doc: String,
    pub kind: ItemKind,
}

impl Parse for Item {
    fn parse(input: ParseStream) -> Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let doc = item_doc(&attrs)?;
        let keyword = input.fork().parse::<Ident>().ok();
        let kind: ItemKind = input.parse()?;
        if !doc.is_empty() && !kind.is_declaration() {
            let keyword = keyword.map_or_else(String::new, |k| k.to_string());
            return Err(Error::new(
                attrs[0].span(),
                format!("`{keyword}` declares nothing a doc comment could describe; use `//` for a comment here"),
            ));
        }
        Ok(Item { doc, kind })
    }
}

/// The text of the doc comments in `attrs`, which may only be doc comments.
fn item_doc(attrs: &[Attribute]) -> Result<String> {
    let mut lines = Vec::new();
    for attr in attrs {
        let line = doc_line(attr).ok_or_else(|| {
            Error::new(
                attr.span(),
                "only `///` doc comments may precede a model item; remove this attribute",
            )
        })?;
        lines.push(line);
    }
    Ok(lines.join("\n"))
}

/// The text of a `///` comment (`#[doc = "..."]`) without its leading space.
pub(crate) fn doc_line(attr: &Attribute) -> Option<String> {
    let syn::Meta::NameValue(meta) = &attr.meta else {
        return None;
    };
    let Expr::Lit(syn::ExprLit {
        lit: syn::Lit::Str(text),
        ..
    }) = &meta.value
    else {
        return None;
    };
    if !meta.path.is_ident("doc") {
        return None;
    }
    let text = text.value();
    Some(text.strip_prefix(' ').unwrap_or(&text).to_owned())
}

/// The items of a model.
pub(crate) enum ItemKind {
    Index(IndexDef),
    Param(ParamDef),
    Input(InputDef),
    Coord(CoordDef),
    Speed(SpeedDef),
    Assume(AssumeDef),
    Frame(FrameDef),
    Point(PointDef),
    Body(BodyDef),
    Element(ElementDef),
    Load(LoadDef),
    Gravity(GravityDef),
    Let(LetDef),
    Fn(FnDef),
    Output(OutputDef),
}

impl ItemKind {
    /// Whether the item declares something named, which doc comments describe.
    fn is_declaration(&self) -> bool {
        !matches!(
            self,
            ItemKind::Index(_) | ItemKind::Assume(_) | ItemKind::Gravity(_)
        )
    }
}

impl Parse for ItemKind {
    fn parse(input: ParseStream) -> Result<Self> {
        let kind = if input.peek(kw::index) {
            ItemKind::Index(input.parse()?)
        } else if input.peek(kw::param) {
            ItemKind::Param(input.parse()?)
        } else if input.peek(kw::input) {
            ItemKind::Input(input.parse()?)
        } else if input.peek(kw::coord) {
            ItemKind::Coord(input.parse()?)
        } else if input.peek(kw::speed) {
            ItemKind::Speed(input.parse()?)
        } else if input.peek(kw::assume) {
            ItemKind::Assume(input.parse()?)
        } else if input.peek(kw::frame) {
            ItemKind::Frame(input.parse()?)
        } else if input.peek(kw::point) {
            ItemKind::Point(input.parse()?)
        } else if input.peek(kw::body) {
            ItemKind::Body(input.parse()?)
        } else if input.peek(kw::spring) || input.peek(kw::damper) {
            ItemKind::Element(input.parse()?)
        } else if input.peek(kw::force) || input.peek(kw::torque) {
            ItemKind::Load(input.parse()?)
        } else if input.peek(kw::gravity) {
            ItemKind::Gravity(input.parse()?)
        } else if input.peek(Token![let]) {
            ItemKind::Let(input.parse()?)
        } else if input.peek(Token![fn]) {
            ItemKind::Fn(input.parse()?)
        } else if input.peek(kw::output) {
            ItemKind::Output(input.parse()?)
        } else {
            return Err(unknown_item(input));
        };
        Ok(kind)
    }
}

fn unknown_item(input: ParseStream) -> Error {
    match input.fork().parse::<Ident>() {
        Ok(word) => Error::new(
            word.span(),
            format!("unknown item `{word}`; start each item with {ITEM_KEYWORDS}"),
        ),
        Err(_) => input.error(format!(
            "expected an item; start each item with {ITEM_KEYWORDS}"
        )),
    }
}

/// `name` or `name[index]`. In a declaration the index is the index set the item ranges
/// over (`zu[corner]`); in a reference to a frame or point it is an index variable or a
/// member (`wheel[corner]`, `wheel[fl]`).
pub(crate) struct IndexedName {
    pub ident: Ident,
    pub index: Option<Ident>,
}

impl Parse for IndexedName {
    fn parse(input: ParseStream) -> Result<Self> {
        let ident = expect(input, "write a name here, like `zu` or `zu[corner]`")?;
        let index = if input.peek(token::Bracket) {
            let content;
            bracketed!(content in input);
            let index = expect(
                &content,
                "write one index name in the brackets: `zu[corner]`",
            )?;
            end_of_group(
                &content,
                "write one index name in the brackets: `zu[corner]`",
            )?;
            Some(index)
        } else {
            None
        };
        Ok(IndexedName { ident, index })
    }
}

/// A unit: `1` or unit names multiplied and divided, with integer powers and
/// parentheses: `kg`, `N*s/m`, `kg*m^2`, `m/s^2`, `1/s`.
pub(crate) struct Unit {
    /// The unit written without spaces: `N*s/m`.
    pub text: String,
}

impl Parse for Unit {
    fn parse(input: ParseStream) -> Result<Self> {
        let mut text = unit_factor(input)?;
        loop {
            if input.peek(Token![*]) {
                input.parse::<Token![*]>()?;
                text.push('*');
            } else if input.peek(Token![/]) {
                input.parse::<Token![/]>()?;
                text.push('/');
            } else {
                return Ok(Unit { text });
            }
            text.push_str(&unit_factor(input)?);
        }
    }
}

const UNIT_HINT: &str = "write a unit like `kg`, `N*s/m`, `kg*m^2` or `1`";

/// `1`, `name` or `(unit)`, with an optional `^n`.
fn unit_factor(input: ParseStream) -> Result<String> {
    let mut text = if input.peek(token::Paren) {
        let content;
        parenthesized!(content in input);
        let inner: Unit = content.parse()?;
        end_of_group(&content, UNIT_HINT)?;
        format!("({})", inner.text)
    } else if input.peek(LitInt) {
        let one: LitInt = input.parse()?;
        if one.to_string() != "1" {
            return Err(Error::new(one.span(), UNIT_HINT));
        }
        "1".to_owned()
    } else {
        expect::<Ident>(input, UNIT_HINT)?.to_string()
    };
    if input.peek(Token![^]) {
        input.parse::<Token![^]>()?;
        text.push('^');
        if input.peek(Token![-]) {
            input.parse::<Token![-]>()?;
            text.push('-');
        }
        let power: LitInt = expect(input, "write a whole-number power: `m^2`, `s^-1`")?;
        if !power.suffix().is_empty() {
            return Err(Error::new(
                power.span(),
                "write a whole-number power without a suffix: `m^2`",
            ));
        }
        text.push_str(power.base10_digits());
    }
    Ok(text)
}

/// A value given once (`expr`) or per member of the declaration's index set (`[e1, e2]`).
pub(crate) enum ValueDef {
    One(Box<Expr>),
    PerMember { span: Span, values: Vec<Expr> },
}

impl Parse for ValueDef {
    fn parse(input: ParseStream) -> Result<Self> {
        if !input.peek(token::Bracket) {
            return Ok(ValueDef::One(Box::new(input.parse()?)));
        }
        let content;
        let bracket = bracketed!(content in input);
        let values = Punctuated::<Expr, Token![,]>::parse_terminated(&content)?;
        Ok(ValueDef::PerMember {
            span: bracket.span.join(),
            values: values.into_iter().collect(),
        })
    }
}

/// `[x, y, z]`: three components.
pub(crate) struct Vec3Def {
    pub span: Span,
    pub components: Box<[Expr; 3]>,
}

impl Parse for Vec3Def {
    fn parse(input: ParseStream) -> Result<Self> {
        if !input.peek(token::Bracket) {
            return Err(input.error("write a vector as three components: `[x, y, z]`"));
        }
        let content;
        let bracket = bracketed!(content in input);
        Vec3Def::in_brackets(bracket.span.join(), &content)
    }
}

impl Vec3Def {
    /// The components inside brackets spanning `span`.
    fn in_brackets(span: Span, content: ParseStream) -> Result<Vec3Def> {
        let components = three(
            span,
            Punctuated::<Expr, Token![,]>::parse_terminated(content)?,
        )?;
        Ok(Vec3Def {
            span,
            components: Box::new(components),
        })
    }
}

/// The three items of a bracketed list, or an error at the brackets.
fn three<T>(span: Span, items: Punctuated<T, Token![,]>) -> Result<[T; 3]> {
    let found = items.len();
    <[T; 3]>::try_from(items.into_iter().collect::<Vec<T>>()).map_err(|_| {
        Error::new(
            span,
            format!("write exactly three components `[x, y, z]`; found {found}"),
        )
    })
}

/// `index corner in [fl, fr, rl, rr];`
pub(crate) struct IndexDef {
    pub name: Ident,
    pub members: Vec<Ident>,
}

impl Parse for IndexDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::index>()?;
        let name = expect(
            input,
            "name the index set: `index corner in [fl, fr, rl, rr];`",
        )?;
        expect::<Token![in]>(
            input,
            "list the members: `index corner in [fl, fr, rl, rr];`",
        )?;
        if !input.peek(token::Bracket) {
            return Err(input.error("list the members in brackets: `[fl, fr, rl, rr]`"));
        }
        let content;
        bracketed!(content in input);
        let members = Punctuated::<Ident, Token![,]>::parse_terminated(&content)?;
        end_item(input, "index")?;
        Ok(IndexDef {
            name,
            members: members.into_iter().collect(),
        })
    }
}

/// `param ms: kg = 400.0;`, `param x[corner]: m = [1.2, 1.2, -1.5, -1.5];`
pub(crate) struct ParamDef {
    pub name: IndexedName,
    pub unit: Unit,
    pub default: ValueDef,
}

impl Parse for ParamDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::param>()?;
        let name = input.parse()?;
        let unit = unit_annotation(input, "param")?;
        expect::<Token![=]>(
            input,
            "give the parameter a default value: `param ms: kg = 400.0;`",
        )?;
        let default = input.parse()?;
        end_item(input, "param")?;
        Ok(ParamDef {
            name,
            unit,
            default,
        })
    }
}

/// `: unit` after a declared name.
fn unit_annotation(input: ParseStream, item: &str) -> Result<Unit> {
    expect::<Token![:]>(
        input,
        &format!("give the {item} a unit after a colon: `{item} name: m`"),
    )?;
    input.parse()
}

/// `input zr: m;`
pub(crate) struct InputDef {
    pub name: IndexedName,
    pub unit: Unit,
}

impl Parse for InputDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::input>()?;
        let name = input.parse()?;
        let unit = unit_annotation(input, "input")?;
        end_item(input, "input")?;
        Ok(InputDef { name, unit })
    }
}

/// `coord zs: m;` or `coord x: m, rate: vx * cos(psi);`
pub(crate) struct CoordDef {
    pub name: IndexedName,
    pub unit: Unit,
    pub rate: Option<Expr>,
}

impl Parse for CoordDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::coord>()?;
        let name = input.parse()?;
        let unit = unit_annotation(input, "coord")?;
        let rate = if input.peek(Token![,]) {
            input.parse::<Token![,]>()?;
            expect::<kw::rate>(
                input,
                "give the rate after the comma: `, rate: vx * cos(psi)`",
            )?;
            expect::<Token![:]>(input, "write `rate: expression`")?;
            Some(input.parse()?)
        } else {
            None
        };
        end_item(input, "coord")?;
        Ok(CoordDef { name, unit, rate })
    }
}

/// `speed vx: m/s;`
pub(crate) struct SpeedDef {
    pub name: IndexedName,
    pub unit: Unit,
}

impl Parse for SpeedDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::speed>()?;
        let name = input.parse()?;
        let unit = unit_annotation(input, "speed")?;
        end_item(input, "speed")?;
        Ok(SpeedDef { name, unit })
    }
}

/// `assume small(phi, theta);`
pub(crate) struct AssumeDef {
    pub small: Vec<Ident>,
}

impl Parse for AssumeDef {
    fn parse(input: ParseStream) -> Result<Self> {
        const HINT: &str = "the only assumption is `small`: `assume small(phi, theta);`";
        input.parse::<kw::assume>()?;
        expect::<kw::small>(input, HINT)?;
        if !input.peek(token::Paren) {
            return Err(input.error(HINT));
        }
        let content;
        parenthesized!(content in input);
        let names = Punctuated::<Ident, Token![,]>::parse_terminated(&content)?;
        end_item(input, "assume")?;
        Ok(AssumeDef {
            small: names.into_iter().collect(),
        })
    }
}

/// `frame body in ground { at: [0, 0, zs], rotate: [x(phi), y(theta)] }` or
/// `frame vehicle in ground { planar: [x, y, psi], speeds: [vx, vy, r] }`.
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
        parse_fields(
            &content,
            "frame",
            "`at`, `rotate`, `planar` or `speeds`",
            |input| {
                if let Some(key) = input.parse::<Option<kw::at>>()? {
                    field(input, key, &mut at, Vec3Def::parse)
                } else if let Some(key) = input.parse::<Option<kw::rotate>>()? {
                    field(input, key, &mut rotate, parse_rotations)
                } else if let Some(key) = input.parse::<Option<kw::planar>>()? {
                    field(input, key, &mut planar, parse_three_idents)
                } else if let Some(key) = input.parse::<Option<kw::speeds>>()? {
                    field(input, key, &mut speeds, parse_three_idents)
                } else {
                    Ok(false)
                }
            },
        )?;
        end_braced_item(input)?;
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

/// `gravity g;`
pub(crate) struct GravityDef {
    pub span: Span,
    pub g: Expr,
}

impl Parse for GravityDef {
    fn parse(input: ParseStream) -> Result<Self> {
        let keyword = input.parse::<kw::gravity>()?;
        let g = input.parse()?;
        end_item(input, "gravity")?;
        Ok(GravityDef {
            span: keyword.span,
            g,
        })
    }
}

/// `let fz[corner] = fz0[corner] + kt * (zr[corner] - zu[corner]);` or
/// `let x[corner] = [a, a, -b, -b];`
pub(crate) struct LetDef {
    pub name: IndexedName,
    pub value: ValueDef,
}

impl Parse for LetDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<Token![let]>()?;
        let name = input.parse()?;
        expect::<Token![=]>(input, "give the value: `let name = expression;`")?;
        let value = input.parse()?;
        end_item(input, "let")?;
        Ok(LetDef { name, value })
    }
}

/// `fn lateral(alpha: rad, fz: N) -> N { let c = c0 * fz; c * alpha }`
pub(crate) struct FnDef {
    pub name: Ident,
    pub args: Vec<FnArg>,
    pub result_unit: Unit,
    pub lets: Vec<FnLet>,
    pub body: Expr,
}

/// `alpha: rad`
pub(crate) struct FnArg {
    pub name: Ident,
    pub unit: Unit,
}

impl Parse for FnArg {
    fn parse(input: ParseStream) -> Result<Self> {
        let name = expect(input, "name the argument: `alpha: rad`")?;
        expect::<Token![:]>(input, "give the argument a unit: `alpha: rad`")?;
        let unit = input.parse()?;
        Ok(FnArg { name, unit })
    }
}

/// `let c = c0 * fz;` inside a function.
pub(crate) struct FnLet {
    pub name: Ident,
    pub value: Expr,
}

impl Parse for FnLet {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<Token![let]>()?;
        let name = expect(input, "name the value: `let c = c0 * fz;`")?;
        expect::<Token![=]>(input, "give the value: `let c = c0 * fz;`")?;
        let value = input.parse()?;
        expect::<Token![;]>(input, "end the `let` with `;`")?;
        Ok(FnLet { name, value })
    }
}

impl Parse for FnDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<Token![fn]>()?;
        let name = expect(
            input,
            "name the function: `fn lateral(alpha: rad) -> N { ... }`",
        )?;
        if !input.peek(token::Paren) {
            return Err(input.error("list the arguments with their units: `(alpha: rad, fz: N)`"));
        }
        let content;
        parenthesized!(content in input);
        let args = Punctuated::<FnArg, Token![,]>::parse_terminated(&content)?;
        expect::<Token![->]>(input, "give the result's unit: `-> N`")?;
        let result_unit = input.parse()?;
        if !input.peek(token::Brace) {
            return Err(
                input.error("write the function body in braces: `{ let c = c0 * fz; c * alpha }`")
            );
        }
        let body;
        braced!(body in input);
        let mut lets = Vec::new();
        while body.peek(Token![let]) {
            lets.push(body.parse()?);
        }
        if body.is_empty() {
            return Err(body
                .error("end the function body with its value: `{ let c = c0 * fz; c * alpha }`"));
        }
        let value = body.parse()?;
        if body.peek(Token![;]) {
            return Err(body.error("remove the `;`: the function's last expression is its value"));
        }
        end_of_group(
            &body,
            "the function's value must come last; move the `let`s before it",
        )?;
        end_braced_item(input)?;
        Ok(FnDef {
            name,
            args: args.into_iter().collect(),
            result_unit,
            lets,
            body: value,
        })
    }
}

/// `output body_accel = der(zs_dot);`
pub(crate) struct OutputDef {
    pub name: IndexedName,
    pub value: Expr,
}

impl Parse for OutputDef {
    fn parse(input: ParseStream) -> Result<Self> {
        input.parse::<kw::output>()?;
        let name = input.parse()?;
        expect::<Token![=]>(input, "give the output's value: `output roll = phi;`")?;
        let value = input.parse()?;
        end_item(input, "output")?;
        Ok(OutputDef { name, value })
    }
}

// ----- helpers ------------------------------------------------------------------

/// Parses a `T`, or fails at the next token with `message`.
fn expect<T: Parse>(input: ParseStream, message: &str) -> Result<T> {
    // A failed parse may have moved the cursor: report where `T` was expected.
    let here = input.fork();
    input.parse().map_err(|_| here.error(message))
}

/// The `;` that ends an item.
fn end_item(input: ParseStream, item: &str) -> Result<()> {
    expect::<Token![;]>(input, &format!("end the `{item}` item with `;`")).map(drop)
}

/// An item that ends with braces may be followed by a `;`.
fn end_braced_item(input: ParseStream) -> Result<()> {
    input.parse::<Option<Token![;]>>().map(drop)
}

/// Fails unless a delimited group has been read completely.
fn end_of_group(content: ParseStream, message: &str) -> Result<()> {
    if content.is_empty() {
        Ok(())
    } else {
        Err(content.error(message))
    }
}

/// The braces of an item with fields.
fn fields_group<'a>(input: ParseStream<'a>, item: &str) -> Result<syn::parse::ParseBuffer<'a>> {
    if !input.peek(token::Brace) {
        return Err(input.error(format!(
            "give the {item}'s fields in braces: `{{ key: value, ... }}`"
        )));
    }
    let content;
    braced!(content in input);
    Ok(content)
}

/// `key: value, key: value` in any order. `field` parses one field if it knows the key
/// at the cursor and returns whether it did.
fn parse_fields(
    input: ParseStream,
    item: &str,
    expected: &str,
    mut field: impl FnMut(ParseStream) -> Result<bool>,
) -> Result<()> {
    while !input.is_empty() {
        if !field(input)? {
            return Err(match input.fork().parse::<Ident>() {
                Ok(key) => Error::new(
                    key.span(),
                    format!("unknown field `{key}` of a {item}; use {expected}"),
                ),
                Err(_) => input.error(format!("expected a field of a {item}: {expected}")),
            });
        }
        if !input.is_empty() {
            expect::<Token![,]>(input, "separate the fields with `,`")?;
        }
    }
    Ok(())
}

/// The `: value` of the field `key`, which may be given only once.
fn field<K: ToTokens, T>(
    input: ParseStream,
    key: K,
    slot: &mut Option<T>,
    value: impl FnOnce(ParseStream) -> Result<T>,
) -> Result<bool> {
    let name = key.to_token_stream();
    if slot.is_some() {
        return Err(Error::new(
            key.span(),
            format!("`{name}` is given twice; keep one"),
        ));
    }
    expect::<Token![:]>(input, &format!("write `{name}: value`"))?;
    *slot = Some(value(input)?);
    Ok(true)
}
