//! The keywords of the `model!` language that are not Rust keywords (`in`, `let` and
//! `fn` are Rust's own and parsed as `Token![in]`, `Token![let]` and `Token![fn]`).
//!
//! They are keywords only where the grammar expects them: `param k: N/m = 1.0` declares
//! a parameter called `k` although `k` is a field keyword of `spring`.

// Items.
syn::custom_keyword!(index);
syn::custom_keyword!(param);
syn::custom_keyword!(input);
syn::custom_keyword!(coord);
syn::custom_keyword!(state);
syn::custom_keyword!(speed);
syn::custom_keyword!(assume);
syn::custom_keyword!(frame);
syn::custom_keyword!(point);
syn::custom_keyword!(body);
syn::custom_keyword!(spring);
syn::custom_keyword!(damper);
syn::custom_keyword!(force);
syn::custom_keyword!(torque);
syn::custom_keyword!(gravity);
syn::custom_keyword!(output);
syn::custom_keyword!(table);

// Words inside items.
syn::custom_keyword!(small);
syn::custom_keyword!(choice);
syn::custom_keyword!(rate);
syn::custom_keyword!(at);
syn::custom_keyword!(on);
syn::custom_keyword!(rotate);
syn::custom_keyword!(planar);
syn::custom_keyword!(free);
syn::custom_keyword!(speeds);
syn::custom_keyword!(mass);
syn::custom_keyword!(inertia);
syn::custom_keyword!(stretch);
syn::custom_keyword!(k);
syn::custom_keyword!(c);

// Rotation axes: `rotate: [x(phi), y(theta)]`.
syn::custom_keyword!(x);
syn::custom_keyword!(y);
syn::custom_keyword!(z);
