{%- import "macros.rs" as m -%}
{% for line in view.banner %}//! {{ line }}
{% endfor -%}
{% for line in view.doc %}//! {{ line }}
{% endfor %}
{{ view.math }}
{% for f in view.functions -%}
{% call m::function(f) %}{% endcall %}
{% endfor %}
/// The closed-loop functions by name, two plants per call ([`math::PairCall`]).
pub const FUNCTIONS: [math::PairCall; {{ view.flat.len() }}] = [
{%- for f in view.flat.iter() %}
    math::PairCall {
        name: "{{ f.name }}",
        call: |inputs, mut out| {
            let y = {{ f.call }};
            {{ f.store }}
        },
    },
{%- endfor %}
];
