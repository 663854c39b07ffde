//! Generated code for a `#![no_std]` crate (a real-time controller): the same items, calling
//! `agebot_rt` instead of `agebot_model::__private`.
//!
//! Every emitter writes its support calls as `::agebot_model::__private::NAME`, and
//! `agebot_rt` exports every such `NAME` that the inherent functions use, with the same
//! signature (its error holds `&'static str` where the std one holds a `String`). So the
//! `no_std` output is the std output with that path replaced, here, in one place, rather
//! than a path threaded through every emitter: the std output stays byte for byte what it was,
//! and the two cannot drift apart function by function. (The backend-trait adapters, which
//! need `Vec`, are left out before this step: [`super::Options::no_std`].)
//!
//! `core` has no `sin`, `sqrt` or `atan2` on `f64`. The items are wrapped in an anonymous
//! `const _: () = { ... };` (the impls inside it still apply to the type) that imports
//! `agebot_rt::math::Float`, so that the emitted `x.sin_cos()` resolves to `libm` without
//! touching the user's namespace.

use proc_macro2::{Group, Ident, Punct, Spacing, Span, TokenStream, TokenTree};
use quote::quote;

/// The `no_std` version of generated `items`: `::agebot_model::__private` becomes
/// `::agebot_rt`, inside a `const _` block that brings `libm` maths into scope.
#[must_use]
pub fn retarget(items: TokenStream) -> TokenStream {
    let items = replace_support_path(items);
    quote! {
        const _: () = {
            // Unused where `std` is in the build (its inherent `f64` methods win).
            #[allow(unused_imports)]
            use ::agebot_rt::math::Float as _;
            #items
        };
    }
}

/// Replaces every `:: agebot_model :: __private` in `tokens`, at any depth, by `:: agebot_rt`.
fn replace_support_path(tokens: TokenStream) -> TokenStream {
    let trees: Vec<TokenTree> = tokens.into_iter().collect();
    let mut out = Vec::with_capacity(trees.len());
    let mut k = 0;
    while k < trees.len() {
        if is_support_path(&trees[k..]) {
            out.push(colon(Spacing::Joint));
            out.push(colon(Spacing::Alone));
            out.push(TokenTree::Ident(Ident::new("agebot_rt", Span::call_site())));
            k += 6;
            continue;
        }
        out.push(match &trees[k] {
            TokenTree::Group(g) => {
                let mut group = Group::new(g.delimiter(), replace_support_path(g.stream()));
                group.set_span(g.span());
                TokenTree::Group(group)
            }
            other => other.clone(),
        });
        k += 1;
    }
    out.into_iter().collect()
}

fn colon(spacing: Spacing) -> TokenTree {
    TokenTree::Punct(Punct::new(':', spacing))
}

/// Whether `t` starts with the six tokens `:: agebot_model :: __private`.
fn is_support_path(t: &[TokenTree]) -> bool {
    let punct = |k: usize| matches!(t.get(k), Some(TokenTree::Punct(p)) if p.as_char() == ':');
    let ident = |k: usize, name: &str| matches!(t.get(k), Some(TokenTree::Ident(i)) if i == name);
    punct(0)
        && punct(1)
        && ident(2, "agebot_model")
        && punct(3)
        && punct(4)
        && ident(5, "__private")
}

#[cfg(test)]
mod tests {
    use super::*;
    use proc_macro2::Delimiter;

    #[test]
    fn the_support_path_is_replaced_at_every_depth_and_nothing_else() {
        let items = quote! {
            fn f(q: &[f64; 1]) -> Result<(), ::agebot_model::__private::KinematicsError> {
                { ::agebot_model::__private::check_finite("q", q) }
            }
            fn g() { ::agebot_model::other::x(); agebot_model::__private::y(); }
        };
        let out = retarget(items).to_string();
        assert!(!out.contains("__private :: KinematicsError"), "{out}");
        assert!(
            !out.contains(":: agebot_model :: __private :: check"),
            "{out}"
        );
        assert!(out.contains(":: agebot_rt :: KinematicsError"), "{out}");
        assert!(out.contains(":: agebot_rt :: check_finite"), "{out}");
        // Only the absolute support path is the generator's.
        assert!(out.contains(":: agebot_model :: other :: x"), "{out}");
        assert!(out.contains("agebot_model :: __private :: y"), "{out}");
        assert!(
            out.contains("use :: agebot_rt :: math :: Float as _"),
            "{out}"
        );
    }

    #[test]
    fn a_delimiter_survives() {
        let out = replace_support_path(quote! { [::agebot_model::__private::A] });
        let TokenTree::Group(g) = out.into_iter().next().expect("one tree") else {
            panic!("not a group")
        };
        assert_eq!(g.delimiter(), Delimiter::Bracket);
        assert_eq!(g.stream().to_string(), ":: agebot_rt :: A");
    }
}
