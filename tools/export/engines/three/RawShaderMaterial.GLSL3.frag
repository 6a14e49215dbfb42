#version 300 es
#define SHADER_TYPE RawShaderMaterial
#define SHADER_NAME 
