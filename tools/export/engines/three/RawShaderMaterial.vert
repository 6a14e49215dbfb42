#define SHADER_TYPE RawShaderMaterial
#define SHADER_NAME 
