{%- import "macros.rs" as m -%}
{% for line in view.banner %}//! {{ line }}
{% endfor -%}
{% for line in view.doc %}//! {{ line }}
{% endfor %}
{{ view.math }}
{% for c in view.constants -%}
{% for line in c.doc %}/// {{ line }}
{% endfor -%}
pub const {{ c.name }}: {{ c.ty }} = {{ c.value }};
{% endfor %}
{% for f in view.functions -%}
{% call m::function(f) %}{% endcall %}
{% endfor %}
{%- if let Some(a) = view.arm %}
{% call m::arm_impl(a) %}{% endcall %}
{%- endif %}
