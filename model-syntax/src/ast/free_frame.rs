//! The `free` frame motion (six coordinates, six body-fixed speeds) and the name lists
//! `[a, b, ...]` that `free`, `planar` and `speeds` take.

use proc_macro2::Span;
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::{bracketed, token, Error, Ident, Result, Token};

use super::mechanics::FrameMotionDef;
use super::syntax::three;

/// `[a, b, c]`: plain names in brackets, of any length (checked by the frame motion).
pub(crate) struct NameList {
    span: Span,
    names: Punctuated<Ident, Token![,]>,
}

impl Parse for NameList {
    fn parse(input: ParseStream) -> Result<Self> {
        if !input.peek(token::Bracket) {
            return Err(input.error("list the names in brackets: `[vx, vy, r]`"));
        }
        let content;
        let bracket = bracketed!(content in input);
        Ok(NameList {
            span: bracket.span.join(),
            names: Punctuated::parse_terminated(&content)?,
        })
    }
}

impl NameList {
    /// Exactly three names (a planar frame's speeds).
    pub(crate) fn three(self) -> Result<[Ident; 3]> {
        three(self.span, self.names)
    }

    /// Exactly six names, or `what` in the error.
    fn six(self, what: &str) -> Result<[Ident; 6]> {
        let found = self.names.len();
        <[Ident; 6]>::try_from(self.names.into_iter().collect::<Vec<_>>())
            .map_err(|_| Error::new(self.span, format!("{what}; found {found}")))
    }
}

/// The motion of a frame with a `free` field: `speeds` is required, `at`, `rotate` and
/// `planar` (flagged in `others`) are refused.
pub(crate) fn free_motion(
    frame: &Ident,
    coords: NameList,
    speeds: Option<NameList>,
    others: &[bool; 3],
) -> Result<FrameMotionDef> {
    if others.iter().any(|&given| given) {
        return Err(Error::new(
            frame.span(),
            "a free frame moves by its `free` coordinates; remove `at`, `rotate` and `planar`",
        ));
    }
    let Some(speeds) = speeds else {
        return Err(Error::new(
            frame.span(),
            "a free frame needs both `free: [x, y, z, roll, pitch, yaw]` and \
             `speeds: [u, v, w, p, q, r]`",
        ));
    };
    Ok(FrameMotionDef::Free {
        coords: coords.six("a free frame has six coordinates `[x, y, z, roll, pitch, yaw]`")?,
        speeds: speeds.six("a free frame has six speeds `[u, v, w, p, q, r]`")?,
    })
}
