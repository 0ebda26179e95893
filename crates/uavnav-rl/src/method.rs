//! The method table (docs/architecture.md, "Methods"): a method is four
//! switches — algorithm, actor body, replay, reward weights — over the
//! shared defaults. Both live in `configs/methods.toml` (compiled in), the
//! one source of the method names and every default.

const METHODS: &str = include_str!("../../../configs/methods.toml");

fn methods_file() -> toml::Table {
    METHODS.parse::<toml::Table>().expect("configs/methods.toml parses")
}

fn methods(file: &toml::Table) -> &toml::Table {
    file["methods"].as_table().expect("configs/methods.toml has a [methods] table")
}

/// The method names, in the order of `configs/methods.toml`.
pub fn names() -> Vec<String> {
    methods(&methods_file()).keys().cloned().collect()
}

/// A method name that is not in the table.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("unknown method `{name}`: allowed are {}", allowed.join(", "))]
pub struct UnknownMethod {
    pub name: String,
    pub allowed: Vec<String>,
}

/// A method's config table before the user's settings: every section of
/// the defaults, then the method's switches.
pub fn base_table(method: &str) -> Result<toml::Table, UnknownMethod> {
    let mut file = methods_file();
    let Some(switches) = methods(&file).get(method).and_then(|v| v.as_table()).cloned() else {
        return Err(UnknownMethod { name: method.to_string(), allowed: names() });
    };
    file.remove("methods");
    let mut base = toml::Table::new();
    base.insert("method".into(), toml::Value::String(method.to_string()));
    base.extend(file);
    base.extend(switches);
    Ok(base)
}
