//! C identifiers for the generated source: the file stem and prefix of a model
//! (`Hmmwv14Published` → `hmmwv14_published`, macros `HMMWV14_PUBLISHED_*`), and DSL
//! names as locals and struct fields that are neither C keywords nor `<math.h>` macros.

/// `CamelCase` as `snake_case`: the file stem and the prefix of every C name.
pub(crate) fn snake_case(name: &str) -> String {
    let mut res = String::new();
    let chars: Vec<char> = name.chars().collect();
    for (i, &c) in chars.iter().enumerate() {
        if c.is_uppercase() {
            let after_lower =
                i > 0 && (chars[i - 1].is_lowercase() || chars[i - 1].is_ascii_digit());
            let before_lower = chars.get(i + 1).is_some_and(|n| n.is_lowercase());
            if i > 0 && (after_lower || (before_lower && chars[i - 1].is_uppercase())) {
                res.push('_');
            }
            res.extend(c.to_lowercase());
        } else {
            res.push(c);
        }
    }
    res
}

/// Words a C99 identifier must not be: the keywords, and the object-like macros of
/// `<math.h>` (with POSIX's `M_PI` and kin, and `errno.h`'s, which `<math.h>` may pull
/// in).
const RESERVED: &[&str] = &[
    "auto",
    "break",
    "case",
    "char",
    "const",
    "continue",
    "default",
    "do",
    "double",
    "else",
    "enum",
    "extern",
    "float",
    "for",
    "goto",
    "if",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "return",
    "short",
    "signed",
    "sizeof",
    "static",
    "struct",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "while",
    "NAN",
    "INFINITY",
    "HUGE_VAL",
    "HUGE_VALF",
    "HUGE_VALL",
    "FP_NAN",
    "FP_INFINITE",
    "FP_ZERO",
    "FP_SUBNORMAL",
    "FP_NORMAL",
    "FP_FAST_FMA",
    "FP_ILOGB0",
    "FP_ILOGBNAN",
    "MATH_ERRNO",
    "MATH_ERREXCEPT",
    "math_errhandling",
    "EDOM",
    "ERANGE",
    "EILSEQ",
    "errno",
    "M_E",
    "M_LOG2E",
    "M_LOG10E",
    "M_LN2",
    "M_LN10",
    "M_PI",
    "M_PI_2",
    "M_PI_4",
    "M_1_PI",
    "M_2_PI",
    "M_2_SQRTPI",
    "M_SQRT2",
    "M_SQRT1_2",
];

/// `name` (already a Rust identifier) as a C identifier: a keyword or macro name gets a
/// trailing `_`, as does a name in `taken` (the function's own arguments, its
/// temporaries).
pub(crate) fn c_identifier(name: &str, taken: impl Fn(&str) -> bool) -> String {
    let mut name = name.to_owned();
    while RESERVED.contains(&name.as_str()) || taken(&name) {
        name.push('_');
    }
    name
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_names_become_snake_case() {
        assert_eq!(snake_case("Hmmwv14Published"), "hmmwv14_published");
        assert_eq!(snake_case("Bicycle"), "bicycle");
        assert_eq!(snake_case("MyQuarterCar"), "my_quarter_car");
        assert_eq!(snake_case("Ride7Car"), "ride7_car");
        assert_eq!(snake_case("HMMWVModel"), "hmmwv_model");
    }

    #[test]
    fn keywords_and_macros_are_renamed() {
        assert_eq!(c_identifier("double", |_| false), "double_");
        assert_eq!(c_identifier("NAN", |_| false), "NAN_");
        assert_eq!(c_identifier("M_PI", |_| false), "M_PI_");
        assert_eq!(c_identifier("x", |n| n == "x"), "x_");
        assert_eq!(c_identifier("ms", |_| false), "ms");
    }
}
