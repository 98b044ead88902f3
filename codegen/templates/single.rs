{%- import "macros.rs" as m -%}
{% for line in view.banner %}//! {{ line }}
{% endfor -%}
{% for line in view.doc %}//! {{ line }}
{% endfor %}
{{ view.math }}
{% for f in view.functions -%}
{% call m::function(f) %}{% endcall %}
{% endfor %}
/// Every function of this module, callable by name ([`crate::Function`]): f64 in, each value
/// rounded once to f32, the f32 result widened exactly to f64.
pub const FUNCTIONS: [crate::Function; {{ view.flat.len() }}] = [
{%- call m::entries(view.flat) %}{% endcall %}
];
