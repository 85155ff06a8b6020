//! No input makes the front end or the resolver panic: valid models with tokens
//! deleted, duplicated, swapped or replaced are parsed and, when they parse, resolved.

use model_dsl::mechanics::System;
use proc_macro2::{Group, Ident, Punct, Spacing, Span, TokenStream, TokenTree};
use proptest::prelude::*;
use proptest::sample::Index;

use super::sources::{textbook, SPECIFICATION};
use super::{invocation_input, tokens};
use crate::lower::parse_model;
use crate::spans::to_syn_error;

/// Identifiers a mutation may put in place of a token: keywords, names of the models,
/// builtins.
const IDENTS: [&str; 32] = [
    "param", "input", "coord", "speed", "frame", "point", "body", "spring", "damper", "force",
    "torque", "gravity", "let", "fn", "output", "index", "in", "at", "on", "ground", "corner",
    "fl", "zs", "x", "mass", "k", "stretch", "if", "else", "der", "pos_z", "sum",
];

/// Punctuation a mutation may insert.
const PUNCTS: [char; 16] = [
    '+', '-', '*', '/', '^', ',', ';', ':', '=', '<', '>', '.', '#', '&', '|', '!',
];

/// Every model the tests know, as the tokens `model!` receives.
fn seeds() -> Vec<TokenStream> {
    let mut seeds: Vec<TokenStream> = textbook().iter().map(|(s, _)| tokens(s)).collect();
    seeds.push(invocation_input(SPECIFICATION));
    seeds
}

/// Parses `input` and resolves the model if it parses; panics are the failure.
fn parse_and_resolve(input: TokenStream) {
    match parse_model(input) {
        Ok(parsed) => {
            if let Err(diags) = System::from_model(&parsed.model) {
                let _ = to_syn_error(&diags, &parsed.spans, Span::call_site());
            }
        }
        Err(error) => {
            let _ = error.to_compile_error();
        }
    }
}

/// A change to one token (counted in pre-order, groups included).
#[derive(Clone, Debug)]
enum Mutation {
    Delete,
    Duplicate,
    SwapWithNext,
    ReplaceByIdent(&'static str),
    InsertPunct(char),
}

fn count_tokens(stream: &TokenStream) -> usize {
    stream
        .clone()
        .into_iter()
        .map(|tree| match &tree {
            TokenTree::Group(g) => 1 + count_tokens(&g.stream()),
            _ => 1,
        })
        .sum()
}

/// `stream` with `mutation` applied at the `target`-th token.
fn mutate(stream: TokenStream, target: usize, mutation: &Mutation) -> TokenStream {
    let mut next = 0;
    rebuild(stream, &mut next, target, mutation)
}

fn rebuild(
    stream: TokenStream,
    next: &mut usize,
    target: usize,
    mutation: &Mutation,
) -> TokenStream {
    let mut trees = Vec::new();
    let mut at = None;
    for tree in stream {
        if *next == target {
            at = Some(trees.len());
        }
        *next += 1;
        trees.push(match tree {
            TokenTree::Group(g) => {
                let inner = rebuild(g.stream(), next, target, mutation);
                let mut group = Group::new(g.delimiter(), inner);
                group.set_span(g.span());
                TokenTree::Group(group)
            }
            other => other,
        });
    }
    if let Some(at) = at {
        apply(&mut trees, at, mutation);
    }
    trees.into_iter().collect()
}

fn apply(trees: &mut Vec<TokenTree>, at: usize, mutation: &Mutation) {
    match mutation {
        Mutation::Delete => {
            trees.remove(at);
        }
        Mutation::Duplicate => trees.insert(at, trees[at].clone()),
        Mutation::SwapWithNext if at + 1 < trees.len() => trees.swap(at, at + 1),
        Mutation::SwapWithNext => {}
        Mutation::ReplaceByIdent(name) => {
            trees[at] = TokenTree::Ident(Ident::new(name, trees[at].span()));
        }
        Mutation::InsertPunct(c) => {
            trees.insert(at, TokenTree::Punct(Punct::new(*c, Spacing::Alone)));
        }
    }
}

#[test]
fn deleting_any_one_token_never_panics() {
    for seed in seeds() {
        for target in 0..count_tokens(&seed) {
            parse_and_resolve(mutate(seed.clone(), target, &Mutation::Delete));
        }
    }
}

#[test]
fn replacing_any_one_token_by_a_name_never_panics() {
    for seed in seeds() {
        for target in 0..count_tokens(&seed) {
            parse_and_resolve(mutate(
                seed.clone(),
                target,
                &Mutation::ReplaceByIdent("corner"),
            ));
        }
    }
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        Just(Mutation::Delete),
        Just(Mutation::Duplicate),
        Just(Mutation::SwapWithNext),
        prop::sample::select(IDENTS.to_vec()).prop_map(Mutation::ReplaceByIdent),
        prop::sample::select(PUNCTS.to_vec()).prop_map(Mutation::InsertPunct),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn mutated_models_never_panic(
        seed in any::<Index>(),
        mutations in prop::collection::vec((mutation(), any::<Index>()), 1..=4),
    ) {
        let seeds = seeds();
        let mut input = seed.get(&seeds).clone();
        for (mutation, target) in &mutations {
            let count = count_tokens(&input);
            if count > 0 {
                input = mutate(input, target.index(count), mutation);
            }
        }
        parse_and_resolve(input);
    }
}
