//! The grammar of `model!` as `syn` parsers: one type per production, with the spans
//! the lowering needs. Expressions stay `syn::Expr` here; [`crate::expr`] checks that
//! they are in the expression language when lowering, so that all expression errors of
//! a model are reported together.

mod declarations;
mod free_frame;
mod mechanics;
mod parts;
mod syntax;
mod table;

use syn::parse::{Parse, ParseStream};
use syn::spanned::Spanned;
use syn::{braced, token, Attribute, Error, Expr, Ident, Result, Token, Visibility};

pub(crate) use declarations::{
    AssumeDef, CoordDef, FnDef, GravityDef, IndexDef, InputDef, LetDef, OutputDef, ParamDef,
    ParamKind, SpeedDef, StateDef,
};
pub(crate) use mechanics::{
    BodyDef, ElementDef, FrameDef, FrameMotionDef, InertiaDef, LawDef, LoadDef, LoadTargetDef,
    PointDef,
};
pub(crate) use parts::{IndexedName, ValueDef, Vec3Def};
use syntax::expect;
pub(crate) use table::TableDef;

use crate::kw;

/// The item keywords, for error messages.
const ITEM_KEYWORDS: &str = "`index`, `param`, `input`, `coord`, `state`, `speed`, `assume`, `frame`, \
    `point`, `body`, `spring`, `damper`, `force`, `torque`, `gravity`, `let`, `fn`, `table` or `output`";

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
        if !attrs.is_empty() && !kind.keeps_doc() {
            let keyword = keyword.map_or_else(String::new, |k| k.to_string());
            return Err(Error::new(
                attrs[0].span(),
                format!("a doc comment on `{keyword}` is not kept anywhere; use `//` for a comment here"),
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
    State(StateDef),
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
    Table(TableDef),
    Output(OutputDef),
}

impl ItemKind {
    /// Whether the IR keeps the doc comment of the item (in its declaration).
    fn keeps_doc(&self) -> bool {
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
        } else if input.peek(kw::state) {
            ItemKind::State(input.parse()?)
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
        } else if input.peek(kw::table) {
            ItemKind::Table(input.parse()?)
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
